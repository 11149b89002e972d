# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig09a_upos
title: "Unstable periodic orbits inside the chaos of Fig 9a (f = 1.35 Hz, Im = 1 A, in phase)"
paper_figure: ""
note: "Beyond the paper: Fig 9a's parameters (model 1, alpha = pi/10, Im1 = Im2 = 1 A, f = 1.35 Hz, phi = 0). One long trajectory from Fig 9a's black initial state (0.57, 8.14) after 300 transient periods; every close return of period 1-6 (strobe points n periods apart within 0.5 in (theta rad, theta-dot rad/s)), at most 30 of each period, is shot by Newton, multiple shooting with two nodes per drive period (converged: every segment's mismatch below 1e-6, at most 12 iterations), and the converged orbits are kept once each up to a cyclic shift of their strobe points. These are the orbits that chaos control (the paper's closing section) would stabilise."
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
  kind: periodic_orbit
  search: close_returns
  initial_state: [0.57, 8.14]
  transient_periods: 300
  search_periods: 2000
  max_period: 6
  radius: 0.5
  max_guesses_per_period: 30
  nodes_per_period: 2
render:
  figure: [orbits_on_attractor, multiplier_moduli]
  width_mm: 160
  height_mm: 75
