# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig13b_exp
title: "Experiment: stepped-amplitude sweep of Im up and down at f = 1.8 Hz, alpha = pi/8, f/2 amplitude"
paper_figure: "13b"
caption: "Amplitude of angle theta_m versus the magnitudes Im1 = Im2 of the current sources for f = 1.8 Hz and phi = 0 rad. a) alpha = pi/10 rad and b) alpha = pi/8 rad. The curves with solid lines correspond to analytical results, while the curves with dashed lines are obtained numerically."
note: "Virtual rig (simulated; docs/model.md §6) read from its encoder log as a measurement: f = 1.8 Hz in phase, Im1 = Im2 held at 20 values from 0.1 A to 2.0 A and back (20 s of settling: the slowest transients decay at about 0.12 1/s, then 16 periods read at each), one continuous log from the paper's initial state (0.57 rad, 5.0 rad/s). theta_m is the f/2 component of theta over the read window, as in fig13b; models 1 and 2 run through the same protocol and are read by the same code; the balance curves are fig13b's. A real rig's stepped-amplitude log replaces the rig with logs: [{file: sweep.csv}]."
model: 1
parameters: {preset: paper, alpha_rad: pi/8}
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8, phase_rad: 0}
solver: {method: arkode-erk, rtol: 1e-8, atol: 1e-10}
analysis:
  kind: stepped_sine
  parameter: amplitude_a
  from: 0.1
  to: 2.0
  count: 20
  settle_s: 20
  sample_periods: 16
  initial_state: [0.57, 5.0]
  simulate: ["1", "2"]
  rig: {seed: 2302, write_lvm: false}
  models: [fig13b]
render:
  figure: amplitude
  width_mm: 110
  height_mm: 75
