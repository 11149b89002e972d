id: null-drive
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: null
analysis: {kind: equilibria}
