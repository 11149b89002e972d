# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig05
title: "Basins of attraction for the four current pairs"
paper_figure: "5"
caption: "Basins of attraction of the stationary solutions for different values of the currents I1 and I2 and for alpha = pi/6 rad: a) I1 = I2 = -1.0 A; b) I1 = -I2 = -1.0 A; c) I1 = -I2 = 1.0 A; d) I1 = I2 = 1.0 A."
compose:
  panels: [fig05a, fig05b, fig05c, fig05d]
  columns: 2
render:
  height_mm: 140
