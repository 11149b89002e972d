id: int-threads-huge
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}
analysis: {kind: bifurcation, from: 1, to: 2, threads: 100000}
