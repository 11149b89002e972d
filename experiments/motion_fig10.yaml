# yaml-language-server: $schema=../schemas/spec.schema.json
id: motion_fig10
title: "The motion of Fig 10 (f = 1.8 Hz, Im = 1 A, in phase, alpha = pi/10): multi-exposure and a snapshot"
caption: "The pendulum of Fig 10 seen in 3-D: (a) ghosted at evenly spaced instants of its orbit (two drive periods for a period-2 response), the stroboscopic poses opaque and the magnet's path drawn; (b) one snapshot with the coil currents at that instant. An animated WebP of one orbit is written beside the figure."
note: "Same parameters, drive and initial state as fig10; a shorter analysed window (no Lyapunov exponent), since only the motion is drawn."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8, phase_rad: 0}
solver: {method: arkode-erk, rtol: 1e-9, atol: 1e-11}
analysis:
  kind: forced_response
  initial_states: [[0.57, 5.0]]
  transient_periods: 300
  sample_periods: 16
  samples_per_period: 256
  lyapunov: false
render:
  figure: [multi_exposure, snapshot]
  width_mm: 170
  height_mm: 80
  scene: {focus: coils, exposures: 16, animation: true}
