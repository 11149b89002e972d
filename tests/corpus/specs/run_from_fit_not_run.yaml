id: run-from-fit-not-run
model: 1
parameters: {from_fit: no-such-fit}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
render: {enabled: false}
