# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig05_m2
title: "Basins of attraction for the four current pairs (model 2 companion)"
paper_figure: "5"
caption: "Basins of attraction of the stationary solutions for different values of the currents I1 and I2 and for alpha = pi/6 rad: a) I1 = I2 = -1.0 A; b) I1 = -I2 = -1.0 A; c) I1 = -I2 = 1.0 A; d) I1 = I2 = 1.0 A."
compose:
  panels: [fig05a_m2, fig05b_m2, fig05c_m2, fig05d_m2]
  columns: 2
render:
  height_mm: 140
