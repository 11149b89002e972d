# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig08a_exp
title: "Experiment: stepped-sine sweep of f up and down, in phase, local maxima of theta"
paper_figure: "8a"
caption: "Bifurcation diagrams and corresponding Lyapunov exponents as a function of the frequency f obtained for a) and c) in phase and b) and d) out-of-phase coil currents respectively. The black curve is obtained with the following initial condition: theta(0) = 0.57 rad, theta-dot(0) = 5.0 rad/s. The blue curve is obtained for increasing f, where the final state at each iteration is used as the initial state for the next iteration."
note: "Virtual rig (simulated; docs/model.md §6) read from its encoder log as a measurement: Im = 1 A in phase, f held at 20 values from 0.5 Hz to 7 Hz and back (20 s of settling: the slowest transients decay at about 0.12 1/s, then 16 periods read at each), one continuous log from the paper's initial state (0.57 rad, 5.0 rad/s) with a continuous drive phase. Models 1 and 2 run through the same protocol from the same start, read by the same code: their continued branches up and down. The paper's diagram (fig08a) holds each value 200 periods from the previous state, so its transients are longer. A real rig's stepped-sine log replaces the rig with logs: [{file: sweep.csv}]."
model: 1
parameters: {preset: paper, alpha_rad: pi/10}
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1, phase_rad: 0}
solver: {method: arkode-erk, rtol: 1e-8, atol: 1e-10}
analysis:
  kind: stepped_sine
  parameter: frequency_hz
  from: 0.5
  to: 7
  count: 20
  settle_s: 20
  sample_periods: 16
  initial_state: [0.57, 5.0]
  simulate: ["1", "2"]
  rig: {seed: 2201, write_lvm: false}
render:
  figure: [maxima_up, maxima_down]
  width_mm: 160
  height_mm: 60
