# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig02_m2
title: "Equilibrium positions versus I2: Newton-Raphson (model 2 companion)"
paper_figure: "2"
caption: "Location of the equilibrium points obtained for alpha = pi/6 rad, and a) for I1 = -1.0 A, while b) for I1 = 1.0 A."
compose:
  panels: [fig02a_m2, fig02b_m2]
  columns: 2
