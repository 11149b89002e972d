id: null-current
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: constant, current_1_a: null}
analysis: {kind: equilibria}
