# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig17b
title: "Experiment (virtual rig): Im = 1.5 A, f = 3.5 Hz, in phase"
paper_figure: "17b"
caption: "Phase portraits for Im1 = Im2 = 1.5 A, f = 3.5 Hz, phi = 0 (in phase), alpha = pi/6, initial states (0.57, 8.14), (0.0, 0.14), (0.232, -9.968): model 1 (a), experiment (b), model 2 (c)."
note: "Simulated logs of the virtual rig (docs/model.md §6), analysed like measurements: 40 s runs, the last 20 s shown. A real rig's logs can replace them (analysis kind fit or rig-less specs)."
model: 1
parameters: {preset: paper}
drive: {kind: sine, amplitude_1_a: 1.5, amplitude_2_a: 1.5, frequency_hz: 3.5, phase_rad: 0}
analysis:
  kind: rig
  initial_states: [[0.57, 8.14], [0.0, 0.14], [0.232, -9.968]]
  duration_s: 40
  transient_s: 20
  seed: 1700
render:
  title: "experiment (virtual rig)"
  width_mm: 80
  height_mm: 70
