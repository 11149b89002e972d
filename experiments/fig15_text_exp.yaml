# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig15_text_exp
title: "Experiment (virtual rig): Phase portrait and spectrum, f = 1.8 Hz, Im = 0.2 A, in phase, alpha = pi/8 (text reading)"
paper_figure: "15"
caption: "Bifurcation diagrams as a function of the amplitude Im1 = Im2 and plotted for different values of alpha: a) alpha = pi/10 rad and b) alpha = pi/8 rad."
note: "The virtual rig (docs/model.md §6) started by hand from the initial states of fig15_text, run for 120 s at the figure's drive and read from its logs like a measurement (the last 80 s analysed): period class, spectrum, attractors and the largest Lyapunov exponent from the logged states alone. A real rig's logs take its place through a logs spec with the same claims."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/8
drive: {kind: sine, amplitude_1_a: 0.2, amplitude_2_a: 0.2, frequency_hz: 1.8, phase_rad: 0}
analysis:
  kind: rig
  initial_states: [[0.57, 5.0]]
  duration_s: 120
  transient_s: 40
  seed: 3500
  write_lvm: false
  claims: {spectral_peaks: ['0', f, 3f/2, 2f]}
render:
  title: "experiment (virtual rig)"
  figure: [phase_portrait, spectrum]
  width_mm: 160
  height_mm: 62
