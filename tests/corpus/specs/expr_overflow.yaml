id: expr-overflow
model: 1
parameters: {alpha_rad: 1e999}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
