# yaml-language-server: $schema=../schemas/spec.schema.json
id: rig_decay
title: "Virtual rig: free decays from three angles"
note: "Simulated logs (docs/model.md §6): the data the mechanical parameters are fitted to. Bearing friction 1.15 x the table's Stribeck levels."
model: 1
parameters: {preset: paper}
drive: {kind: constant}
analysis:
  kind: rig
  initial_states: [[0.3, 0.0], [0.6, 0.0], [1.0, 0.0]]
  duration_s: 20
  seed: 101
render:
  figure: time_series
  width_mm: 120
  height_mm: 60
