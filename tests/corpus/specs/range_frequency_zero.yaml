id: range-frequency-zero
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: sine, frequency_hz: 0}
analysis: {kind: forced_response}
