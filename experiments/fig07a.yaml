# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig07a
title: "Period map over (Im1 = Im2, f), in phase, alpha = pi/6"
paper_figure: "7a"
caption: "Two-parameter bifurcation diagrams obtained when the current sources are a) in phase and b) out of phase in the plane (Im1 = Im2, f) and for alpha = pi/6 rad."
note: "The paper states no initial state, transient, window or tolerance (docs/model.md §3.3). Every cell starts at (0.57, 5.0) (the paper's usual state), 300 transient and 64 sampled drive periods, strobe tolerance 1e-3 rad; fixed-step RK4 with no step longer than 1 ms and at least 64 steps per period. The sensitivity of the classes to these choices is measured on a sample and reported."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/6
  sigma_nm_per_a: fit
drive:
  kind: sine
  amplitude_1_a: 1
  amplitude_2_a: 1
  frequency_hz: 1
  phase_rad: 0
analysis:
  kind: period_map
  frequency_hz: {from: 0.2, to: 10, count: 200}
  amplitude_a: {from: 0, to: 5, count: 200}
  initial_state: [0.57, 5.0]
  transient_periods: 300
  sample_periods: 64
  tolerance_rad: 1e-3
  steps_per_period: 64
  max_step_s: 1e-3
  sensitivity_sample: 200
  reference_sample: 24
  claims: {small_amplitude_a: 0.5, sensitive_above_hz: 4}
render:
  width_mm: 90
  height_mm: 80
