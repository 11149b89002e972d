id: cost-bifurcation-1e6-values
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}
analysis: {kind: bifurcation, parameter: frequency_hz, from: 0.1, to: 10, count: 1000000}
