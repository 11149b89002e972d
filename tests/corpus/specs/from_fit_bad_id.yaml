id: from-fit-bad-id
model: 1
parameters: {from_fit: Fit_A}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
