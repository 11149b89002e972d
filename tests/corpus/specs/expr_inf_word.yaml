id: expr-inf-word
model: 1
parameters: {alpha_rad: inf}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
