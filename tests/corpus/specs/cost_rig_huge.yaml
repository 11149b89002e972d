id: cost-rig-huge
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: constant}
analysis: {kind: rig, initial_states: [[0, 0], [0.1, 0], [0.2, 0], [0.3, 0], [0.4, 0]], duration_s: 3600}
