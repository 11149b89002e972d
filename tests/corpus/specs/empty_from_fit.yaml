id: empty-from-fit
model: 1
parameters: {from_fit: []}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
