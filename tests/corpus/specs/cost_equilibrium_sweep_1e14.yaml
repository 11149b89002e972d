id: cost-equilibrium-sweep-1e14
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibrium_sweep, from_a: -1, to_a: 1, count: 1000000, grid_points: 100000000}
