# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig19c
title: "Model 2, paper parameters: Im = 1.5 A, f = 4.0 Hz, in phase"
paper_figure: "19c"
caption: "Phase portraits for Im1 = Im2 = 1.5 A, f = 4.0 Hz, phi = 0 (in phase), alpha = pi/6, initial states (+-0.57, +-8.14): model 1 (a), experiment (b), model 2 (c)."
note: "Window and classification as the experiment's: a transient of 20 s, then 20 s sampled; strobe points closer than 0.03 rad are one, still below 5 mrad."
model: 2
parameters: {preset: paper}
drive: {kind: sine, amplitude_1_a: 1.5, amplitude_2_a: 1.5, frequency_hz: 4.0, phase_rad: 0}
solver:
  method: arkode-erk
  rtol: 1e-9
  atol: 1e-11
analysis:
  kind: forced_response
  initial_states: [[0.57, 8.14], [0.57, -8.14], [-0.57, -8.14], [-0.57, 8.14]]
  transient_periods: 80
  sample_periods: 80
  samples_per_period: 128
  lyapunov_periods: 64
  tolerance_rad: 0.03
  still_threshold_rad: 5e-3
render:
  title: "model 2, paper parameters"
  width_mm: 80
  height_mm: 70
