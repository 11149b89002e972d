id: scene-time-negative
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: trajectory, initial_state: [0.5, 0], duration_s: 2}
render: {figure: snapshot, scene: {times_s: [-1]}}
