id: cost-basins-1e10-cells
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: basins, theta_rad: {from: -3, to: 3, count: 100000}, velocity_rad_per_s: {from: -1, to: 1, count: 100000}}
