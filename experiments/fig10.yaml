# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig10
title: "Phase portrait and spectrum, f = 1.8 Hz, Im = 1 A, in phase, alpha = pi/10"
paper_figure: "10"
caption: "a) Phase portrait of the system when f = 1.8 Hz, Im1 = Im2 = 1 A, phi = 0 rad and alpha = pi/10 rad. b) Corresponding frequency spectrum of angular displacement."
note: "The paper gives no initial state for Figs 10-12; (0.57, 5.0) of Fig 8 is used. The paper calls this response period-3 while naming f/2 and 3f/2 (docs/model.md §3.6); the period code is computed."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
drive:
  kind: sine
  amplitude_1_a: 1
  amplitude_2_a: 1
  frequency_hz: 1.8
  phase_rad: 0
solver:
  method: arkode-erk
  rtol: 1e-9
  atol: 1e-11
analysis:
  kind: forced_response
  initial_states: [[0.57, 5.0]]
  transient_periods: 300
  sample_periods: 120
  samples_per_period: 256
  lyapunov_periods: 128
  claims: {spectral_peaks: [f/2, 3f/2]}
render:
  figure: [phase_portrait, spectrum]
  width_mm: 160
  height_mm: 62
