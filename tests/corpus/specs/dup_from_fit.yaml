id: dup-from-fit
model: 1
parameters: {from_fit: [fit-a, fit-b, fit-a]}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
