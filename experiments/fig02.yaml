# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig02
title: "Equilibrium positions versus I2: Newton-Raphson and the approximate roots"
paper_figure: "2"
caption: "Location of the equilibrium points obtained for alpha = pi/6 rad, and a) for I1 = -1.0 A, while b) for I1 = 1.0 A."
compose:
  panels: [fig02a, fig02b]
  columns: 2
