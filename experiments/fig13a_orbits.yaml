# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig13a_orbits
title: "The f/2 orbit of Fig 13a continued in Im, over the harmonic balance and the simulations"
paper_figure: ""
note: "Beyond the paper: Fig 13a's setup (model 1, alpha = pi/10, f = 1.8 Hz, in phase, Im1 = Im2 = Im). The period-2 orbit (the f/2 response of Fig 13) found at 1.5 A from (0.57, 5.0) is continued both ways in Im by pseudo-arclength (multiple shooting, two nodes per drive period), stable and unstable, with its folds and period doublings, and drawn as its f/2 amplitude theta_m over fig13a's harmonic balance and simulations; each of fig13a's model-1 simulations is compared with the branch's stable stretch at its Im."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
drive:
  kind: sine
  amplitude_1_a: 1.5
  amplitude_2_a: 1.5
  frequency_hz: 1.8
  phase_rad: 0
solver:
  method: arkode-erk
  rtol: 1e-8
  atol: 1e-10
analysis:
  kind: continuation
  parameter: amplitude_a
  from: 0.1
  to: 2.0
  period: 2
  initial_state: [0.57, 5.0]
  transient_periods: 300
  initial_step: 0.01
  max_step: 0.05
  max_points: 200
  nodes_per_period: 2
  over: fig13a
render:
  figure: [branch, multipliers]
  width_mm: 160
  height_mm: 100
