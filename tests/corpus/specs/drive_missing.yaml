id: drive-missing
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
analysis: {kind: equilibria}
