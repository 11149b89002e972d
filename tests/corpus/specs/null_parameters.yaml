id: null-parameters
model: 1
parameters:
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
