id: cost-harmonic-balance-huge
model: hb
parameters: {sigma_nm_per_a: 1.5e-3}
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}
analysis: {kind: harmonic_balance, count: 100000, start_amplitudes: 1000, start_phases: 1000}
