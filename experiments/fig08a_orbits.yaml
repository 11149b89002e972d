# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig08a_orbits
title: "The period-2 orbit of Fig 8a continued in f, over the brute-force diagram"
paper_figure: ""
note: "Beyond the paper: Fig 8a's setup (model 1, α = π/10, Im = 1 A, in phase). The period-2 orbit that the brute force finds at 2.5 Hz is continued both ways in f by pseudo-arclength (multiple shooting with two nodes per drive period, monodromy from the variational equations, every point's residual below 1e-6), stable and unstable, with its folds and period doublings; drawn over fig08a's maxima."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
drive:
  kind: sine
  amplitude_1_a: 1
  amplitude_2_a: 1
  frequency_hz: 2.5
  phase_rad: 0
solver:
  method: arkode-erk
  rtol: 1e-8
  atol: 1e-10
analysis:
  kind: continuation
  parameter: frequency_hz
  from: 1.5
  to: 3.5
  period: 2
  initial_state: [0.57, 5.0]
  transient_periods: 300
  initial_step: 0.01
  max_step: 0.1
  max_points: 300
  nodes_per_period: 2
  over: fig08a
render:
  figure: [branch, multipliers]
  width_mm: 160
  height_mm: 70
