# yaml-language-server: $schema=../schemas/spec.schema.json
id: rig_ac_model_a
title: "The rig as model 1: Im = 0.5 A, f = 3.0 Hz, in phase"
note: "The drive and initial state of fig18b, on the virtual rig reduced to model 1 (as_model): logs of the model itself, for fit_ac_m1_model."
model: 1
parameters: {preset: paper}
drive: {kind: sine, amplitude_1_a: 0.5, amplitude_2_a: 0.5, frequency_hz: 3.0, phase_rad: 0}
analysis:
  kind: rig
  as_model: true
  initial_states: [[0.57, 8.14]]
  duration_s: 40
  transient_s: 20
  seed: 1810
render:
  title: "the rig as model 1"
  width_mm: 80
  height_mm: 70
