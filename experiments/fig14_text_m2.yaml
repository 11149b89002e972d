# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig14_text_m2
title: "Phase portrait and spectrum, f = 1.8 Hz, Im = 0.2 A, in phase, alpha = pi/10 (text reading) (model 2 companion)"
paper_figure: "14 (model 2)"
caption: "Bifurcation diagrams as a function of the amplitude Im1 = Im2 and plotted for different values of alpha: a) alpha = pi/10 rad and b) alpha = pi/8 rad."
note: "Text reading of Fig 14 (docs/model.md §3.4): a) phase portrait, b) spectrum at f = 1.8 Hz, Im = 0.2 A, alpha = pi/10; paper: peaks at 0, 1.8, 2.7, 3.6 Hz. The caption reading is fig14_caption."
model: 2
parameters:
  preset: paper
  alpha_rad: pi/10
drive:
  kind: sine
  amplitude_1_a: 0.2
  amplitude_2_a: 0.2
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
  claims: {spectral_peaks: ['0', f, 3f/2, 2f]}
render:
  figure: [phase_portrait, spectrum]
  width_mm: 160
  height_mm: 62
