# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig13a
title: "Amplitude theta_m versus Im: harmonic balance and simulation, f = 1.8 Hz, alpha = pi/10"
paper_figure: "13a"
caption: "Amplitude of angle theta_m versus the magnitudes Im1 = Im2 of the current sources for f = 1.8 Hz and phi = 0 rad. a) alpha = pi/10 rad and b) alpha = pi/8 rad. The curves with solid lines correspond to analytical results, while the curves with dashed lines are obtained numerically."
note: "Analytical: the paper's Eq. (20) (solid) and our own Galerkin balance of Eq. (17) (points). Numerical: f/2 amplitude of simulations of the approximate model and of model 1 from (0.57, 5.0). The paper does not say which model its dashed curve simulates. eta as printed (factor 9)."
model: hb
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
  method: cvode-adams
  rtol: 1e-9
  atol: 1e-11
analysis:
  kind: harmonic_balance
  from_a: 0.1
  to_a: 2.0
  count: 20
  initial_state: [0.57, 5.0]
  simulate: [hb, "1", "2"]
  transient_periods: 200
  sample_response_periods: 20
  claims: {agrees_above_a: 0.5, tolerance: 0.1}
render:
  width_mm: 80
  height_mm: 65
