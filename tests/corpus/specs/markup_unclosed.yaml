id: markup-unclosed
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: potential, points: 51}
render: {y_label: "<b>U"}
