id: expr-sqrt-negative
model: 1
parameters: {alpha_rad: sqrt(-1)}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
