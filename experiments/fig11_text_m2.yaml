# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig11_text_m2
title: "Phase portrait and spectrum, f = 2 Hz, Im = 1 A, out of phase, alpha = pi/8 (text; model 2 companion)"
paper_figure: "11 (model 2)"
caption: "a) Phase portrait of the system when f = 2.0 Hz, Im1 = Im2 = 1 A, phi = pi rad and alpha = pi/10 rad. b) Corresponding frequency spectrum of angular displacement."
note: "The text's reading alpha = pi/8 of Fig 11 (docs/model.md §3.5). The paper gives no initial state for Figs 10-12; (0.57, 5.0) of Fig 8 is used."
model: 2
parameters:
  preset: paper
  alpha_rad: pi/8
drive:
  kind: sine
  amplitude_1_a: 1
  amplitude_2_a: 1
  frequency_hz: 2.0
  phase_rad: pi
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
  claims: {spectral_peaks: [f/3, f, 5f/3]}
render:
  figure: [phase_portrait, spectrum]
  width_mm: 160
  height_mm: 62
