# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig08a_pd_sweep
title: "Fig 8a's setup swept finely around the period doublings of its period-2 orbit"
paper_figure: ""
note: "Beyond the paper: the brute-force check of fig08a_orbits_zoom. Fig 8a's parameters, f from 2.25 to 2.65 Hz in steps of 0.005 Hz, continued up and down from a point of the period-2 orbit at 2.5 Hz (θ, θ̇) = (−0.690, −8.409), so both chains start on that orbit's basin."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
drive:
  kind: sine
  amplitude_1_a: 1
  amplitude_2_a: 1
  frequency_hz: 1
  phase_rad: 0
solver:
  method: arkode-erk
  rtol: 1e-8
  atol: 1e-10
analysis:
  kind: bifurcation
  parameter: frequency_hz
  from: 2.25
  to: 2.65
  count: 81
  initial_state: [-0.690, -8.409]
  branches: [up, down]
  transient_periods: 300
  sample_periods: 32
  lyapunov: false
render:
  figure: [maxima, period]
  width_mm: 160
  height_mm: 60
