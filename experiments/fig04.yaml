# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig04
title: "Potential U(theta) for the four current pairs"
paper_figure: "4"
caption: "Shape of the potential U for different values of the coil currents I1, I2 and for alpha = pi/6 rad. a) I1 = I2 = -1.0 A. b) I1 = -I2 = -1.0 A. c) I1 = -I2 = 1.0 A. d) I1 = I2 = 1.0 A."
compose:
  panels: [fig04a, fig04b, fig04c, fig04d]
  columns: 2
