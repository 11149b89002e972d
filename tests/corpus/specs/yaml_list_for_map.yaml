id: yaml-list-for-map
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: [constant, 1, 1]
analysis: {kind: equilibria}
