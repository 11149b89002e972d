# yaml-language-server: $schema=../schemas/spec.schema.json
id: rig_ramp
title: "Virtual rig: coil 1 ramped from 0 to 2.5 A in 20 s, from rest"
note: "Simulated log (docs/model.md §6): the quasi-static equilibrium moves away from coil 1; data for the torque fits."
model: 1
parameters: {preset: paper}
drive: {kind: constant}
analysis:
  kind: rig
  initial_states: [[0.0, 0.0]]
  duration_s: 20
  ramp: {from_a: [0, 0], to_a: [2.5, 0]}
  seed: 201
render:
  figure: time_series
  width_mm: 120
  height_mm: 60
