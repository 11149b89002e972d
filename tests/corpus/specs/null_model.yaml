id: null-model
model: ~
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
