id: cost-forced-long-transient
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 0.01}
analysis: {kind: forced_response, transient_periods: 1e7}
