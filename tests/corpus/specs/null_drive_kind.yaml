id: null-drive-kind
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: null}
analysis: {kind: equilibria}
