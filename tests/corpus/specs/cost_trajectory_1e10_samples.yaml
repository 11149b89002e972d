id: cost-trajectory-1e10-samples
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: trajectory, initial_state: [0.5, 0], duration_s: 1e6, sample_rate_hz: 1e4}
