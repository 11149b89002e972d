# yaml-language-server: $schema=../schemas/spec.schema.json
id: motion_fig10_filmstrip
title: "Filmstrip of Fig 10's orbit: six instants over two drive periods"
caption: "The pendulum of Fig 10 at six evenly spaced instants of its period-2 orbit, with the coil currents (rings and arrows) at each instant."
note: "Same run as motion_fig10."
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
  figure: filmstrip
  width_mm: 180
  height_mm: 44
  scene: {focus: coils, frames: 6, elevation_deg: 20}
