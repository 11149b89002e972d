# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig21b
title: "Experiment (virtual rig): Im = 0.5 A, f = 4.5 Hz, out of phase"
paper_figure: "21b"
caption: "Phase portraits for Im1 = Im2 = 0.5 A, f = 4.5 Hz, phi = pi (out of phase), alpha = pi/6, initial states (1.6, 5.5): model 1 (a), experiment (b), model 2 (c)."
note: "Simulated logs of the virtual rig (docs/model.md §6), analysed like measurements: 40 s runs, the last 20 s shown. A real rig's logs can replace them (analysis kind fit or rig-less specs)."
model: 1
parameters: {preset: paper}
drive: {kind: sine, amplitude_1_a: 0.5, amplitude_2_a: 0.5, frequency_hz: 4.5, phase_rad: pi}
analysis:
  kind: rig
  initial_states: [[1.6, 5.5]]
  duration_s: 40
  transient_s: 20
  seed: 2100
render:
  title: "experiment (virtual rig)"
  width_mm: 80
  height_mm: 70
