# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig04_m2
title: "Potential U(theta) for the four current pairs (model 2 companion)"
paper_figure: "4"
caption: "Shape of the potential U for different values of the coil currents I1, I2 and for alpha = pi/6 rad. a) I1 = I2 = -1.0 A. b) I1 = -I2 = -1.0 A. c) I1 = -I2 = 1.0 A. d) I1 = I2 = 1.0 A."
compose:
  panels: [fig04a_m2, fig04b_m2, fig04c_m2, fig04d_m2]
  columns: 2
