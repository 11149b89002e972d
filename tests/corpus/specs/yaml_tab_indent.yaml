id: yaml-tab-indent
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive:
	kind: constant
analysis: {kind: equilibria}
