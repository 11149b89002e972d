# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig08a_orbits_zoom
title: "The period-2 orbit of Fig 8a continued in f, over a fine brute-force sweep"
paper_figure: ""
note: "Beyond the paper: Fig 8a's setup (model 1, α = π/10, Im = 1 A, in phase). The period-2 orbit that the brute force finds at 2.5 Hz is continued both ways in f by pseudo-arclength (Newton shooting, monodromy from the variational equations), stable and unstable, with its folds and period doublings; drawn over fig08a_pd_sweep's maxima (steps of 0.005 Hz): each period doubling found here is compared with the sweep's change of period code."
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
  from: 2.25
  to: 2.65
  period: 2
  initial_state: [0.57, 5.0]
  transient_periods: 300
  initial_step: 0.01
  max_step: 0.05
  max_points: 300
  over: fig08a_pd_sweep
render:
  figure: [branch, multipliers]
  width_mm: 160
  height_mm: 70
