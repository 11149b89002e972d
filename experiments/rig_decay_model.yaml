# yaml-language-server: $schema=../schemas/spec.schema.json
id: rig_decay_model
title: "The rig as model 1: free decays from three angles"
note: "The virtual rig reduced to model 1 (as_model: a point magnet, coils at their nominal angles with unit gain, the table's bearing), its encoder and noise kept: logs of the model itself, for fit_decay_model."
model: 1
parameters: {preset: paper}
drive: {kind: constant}
analysis:
  kind: rig
  as_model: true
  initial_states: [[0.3, 0.0], [0.6, 0.0], [1.0, 0.0]]
  duration_s: 20
  seed: 111
render:
  figure: time_series
  width_mm: 120
  height_mm: 60
