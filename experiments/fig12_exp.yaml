# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig12_exp
title: "Experiment (virtual rig): Phase portrait and spectrum, f = 2 Hz, Im = 0.4 A, out of phase, alpha = pi/10"
paper_figure: "12"
caption: "a) Phase portrait of the system when f = 2.0 Hz, Im1 = Im2 = 400 mA, phi = pi rad and alpha = pi/10 rad. b) Corresponding frequency spectrum of angular displacement."
note: "The virtual rig (docs/model.md §6) started by hand from the initial states of fig12, run for 120 s at the figure's drive and read from its logs like a measurement (the last 80 s analysed): period class, spectrum, attractors and the largest Lyapunov exponent from the logged states alone. A real rig's logs take its place through a logs spec with the same claims."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
drive: {kind: sine, amplitude_1_a: 0.4, amplitude_2_a: 0.4, frequency_hz: 2.0, phase_rad: pi}
analysis:
  kind: rig
  initial_states: [[0.57, 5.0]]
  duration_s: 120
  transient_s: 40
  seed: 3200
  write_lvm: false
  claims: {spectral_peaks: [f, 3f]}
render:
  title: "experiment (virtual rig)"
  figure: [phase_portrait, spectrum]
  width_mm: 160
  height_mm: 62
