id: cost-png-huge
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
render: {width_mm: 500, height_mm: 500, dpi: 1200}
