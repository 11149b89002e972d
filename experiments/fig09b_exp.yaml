# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig09b_exp
title: "Experiment (virtual rig): Four initial states at f = 1.35 Hz, Im = 1 A, out of phase, alpha = pi/10"
paper_figure: "9b"
caption: "Phase portraits illustrating the multistability of the system for parameters: f = 1.35 Hz, alpha = pi/10 rad and Im1 = Im2 = 1.0 A. Subfigure a) is obtained for in-phase (phi = 0 rad) coil currents, while b) corresponds to out of phase (phi = pi rad) coil currents."
note: "The virtual rig (docs/model.md §6) started by hand from the initial states of fig09b, run for 120 s at the figure's drive and read from its logs like a measurement (the last 80 s analysed): period class, spectrum, attractors and the largest Lyapunov exponent from the logged states alone. A real rig's logs take its place through a logs spec with the same claims."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.35, phase_rad: pi}
analysis:
  kind: rig
  initial_states: [[0.57, 8.14], [0.57, -8.14], [-0.57, -8.14], [-0.57, 8.14]]
  duration_s: 120
  transient_s: 40
  seed: 2910
  write_lvm: false
  claims: {coexisting_chaotic_attractors: 4}
render:
  title: "experiment (virtual rig)"
  figure: phase_portrait
  width_mm: 80
  height_mm: 70
