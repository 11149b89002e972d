# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig08a
title: "Bifurcation diagram and Lyapunov exponent versus f, in phase"
paper_figure: "8a,c"
caption: "Bifurcation diagrams and corresponding Lyapunov exponents as a function of the frequency f obtained for a) and c) in phase and b) and d) out-of-phase coil currents respectively. The black curve is obtained with the following initial condition: theta(0) = 0.57 rad, theta-dot(0) = 5.0 rad/s. The blue curve is obtained for increasing f, where the final state at each iteration is used as the initial state for the next iteration."
note: "Caption initial state (0.57, 5.0); the text says (-0.57, 5.0) (docs/model.md §3.5). The sweep starts at 0.2 Hz (Table 1's lower bound) instead of 0. Transient 200 and window 32 drive periods, Lyapunov over 32 periods: the paper states none."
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
  from: 0.2
  to: 7
  count: 1000
  initial_state: [0.57, 5.0]
  branches: [fixed, up]
  transient_periods: 200
  sample_periods: 32
  lyapunov_periods: 32
  check_by_shooting: true
render:
  figure: [maxima, lyapunov]
  width_mm: 160
  height_mm: 60
