# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig20b
title: "Experiment (virtual rig): Im = 1.0 A, f = 3.5 Hz, out of phase"
paper_figure: "20b"
caption: "Phase portraits for Im1 = Im2 = 1.0 A, f = 3.5 Hz, phi = pi (out of phase), alpha = pi/6, initial states (+-0.57, +-8.14) and (0, 5.0): model 1 (a), experiment (b), model 2 (c)."
note: "Simulated logs of the virtual rig (docs/model.md §6), analysed like measurements: 40 s runs, the last 20 s shown. A real rig's logs can replace them (analysis kind fit or rig-less specs)."
model: 1
parameters: {preset: paper}
drive: {kind: sine, amplitude_1_a: 1.0, amplitude_2_a: 1.0, frequency_hz: 3.5, phase_rad: pi}
analysis:
  kind: rig
  initial_states: [[0.57, 8.14], [0.57, -8.14], [-0.57, -8.14], [-0.57, 8.14], [0.0, 5.0]]
  duration_s: 40
  transient_s: 20
  seed: 2000
render:
  title: "experiment (virtual rig)"
  width_mm: 80
  height_mm: 70
