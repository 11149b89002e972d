id: range-alpha-too-big
model: 1
parameters: {alpha_rad: 2}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
