# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig11_exp
title: "Experiment (virtual rig): Phase portrait and spectrum, f = 2 Hz, Im = 1 A, out of phase, alpha = pi/10 (caption)"
paper_figure: "11"
caption: "a) Phase portrait of the system when f = 2.0 Hz, Im1 = Im2 = 1 A, phi = pi rad and alpha = pi/10 rad. b) Corresponding frequency spectrum of angular displacement."
note: "The virtual rig (docs/model.md §6) started by hand from the initial states of fig11, run for 120 s at the figure's drive and read from its logs like a measurement (the last 80 s analysed): period class, spectrum, attractors and the largest Lyapunov exponent from the logged states alone. A real rig's logs take its place through a logs spec with the same claims."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 2.0, phase_rad: pi}
analysis:
  kind: rig
  initial_states: [[0.57, 5.0]]
  duration_s: 120
  transient_s: 40
  seed: 3100
  write_lvm: false
  claims: {spectral_peaks: [f/3, f, 5f/3]}
render:
  title: "experiment (virtual rig)"
  figure: [phase_portrait, spectrum]
  width_mm: 160
  height_mm: 62
