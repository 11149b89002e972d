# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig09
title: "Coexisting attractors at f = 1.35 Hz: in phase (a) and out of phase (b)"
paper_figure: "9"
caption: "Phase portraits illustrating the multistability of the system for parameters: f = 1.35 Hz, alpha = pi/10 rad and Im1 = Im2 = 1.0 A. Subfigure a) is obtained for in-phase (phi = 0 rad) coil currents, while b) corresponds to out of phase (phi = pi rad) coil currents."
compose:
  panels: [fig09a, fig09b]
  columns: 2
render: {width_mm: 160, height_mm: 75}
