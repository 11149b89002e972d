# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig09a
title: "Four initial states at f = 1.35 Hz, Im = 1 A, in phase, alpha = pi/10"
paper_figure: "9a"
caption: "Phase portraits illustrating the multistability of the system for parameters: f = 1.35 Hz, alpha = pi/10 rad and Im1 = Im2 = 1.0 A. Subfigure a) is obtained for in-phase (phi = 0 rad) coil currents, while b) corresponds to out of phase (phi = pi rad) coil currents."
note: "Black (0.57, 8.14), blue (0.57, -8.14), magenta (-0.57, -8.14), green (-0.57, 8.14)."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
drive:
  kind: sine
  amplitude_1_a: 1
  amplitude_2_a: 1
  frequency_hz: 1.35
  phase_rad: 0
solver:
  method: arkode-erk
  rtol: 1e-9
  atol: 1e-11
analysis:
  kind: forced_response
  initial_states: [[0.57, 8.14], [0.57, -8.14], [-0.57, -8.14], [-0.57, 8.14]]
  transient_periods: 300
  sample_periods: 120
  samples_per_period: 256
  lyapunov_periods: 128
  claims: {coexisting_chaotic_attractors: 4}
render:
  figure: phase_portrait
  width_mm: 80
  height_mm: 70
