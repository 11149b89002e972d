id: dup-peaks
model: 1
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}
analysis: {kind: forced_response, claims: {spectral_peaks: [f/2, f/2]}}
