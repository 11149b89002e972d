# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig21c_fit
title: "Model 2, parameters fitted to the rig: Im = 0.5 A, f = 4.5 Hz, out of phase"
paper_figure: "21c"
caption: "Phase portraits for Im1 = Im2 = 0.5 A, f = 4.5 Hz, phi = pi (out of phase), alpha = pi/6, initial states (1.6, 5.5): model 1 (a), experiment (b), model 2 (c)."
note: "Window and classification as the experiment's: a transient of 20 s, then 20 s sampled; strobe points closer than 0.03 rad are one, still below 5 mrad."
model: 2
parameters: {preset: paper, from_fit: [fit_decay, fit_ac_m2]}
drive: {kind: sine, amplitude_1_a: 0.5, amplitude_2_a: 0.5, frequency_hz: 4.5, phase_rad: pi}
solver:
  method: arkode-erk
  rtol: 1e-9
  atol: 1e-11
analysis:
  kind: forced_response
  initial_states: [[1.6, 5.5]]
  transient_periods: 90
  sample_periods: 90
  samples_per_period: 128
  lyapunov_periods: 64
  tolerance_rad: 0.03
  still_threshold_rad: 5e-3
render:
  title: "model 2, fitted to the rig"
  width_mm: 80
  height_mm: 70
