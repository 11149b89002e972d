# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig02a_m2
title: "Equilibrium positions versus I2, I1 = -1 A (model 2 companion)"
paper_figure: "2a"
caption: "Location of the equilibrium points obtained for alpha = pi/6 rad, and a) for I1 = -1.0 A."
note: "Newton-Raphson roots of the equilibrium condition with model 2's Gaussian torque of Eq. (9); the approximate roots of Eq. (13) are written for model 1 and do not apply."
model: 2
parameters:
  preset: paper
  alpha_rad: pi/6
drive:
  kind: constant
  current_1_a: -1
  current_2_a: 0
analysis:
  kind: equilibrium_sweep
  parameter: current_2_a
  from_a: -2.5
  to_a: 2.5
  count: 501
outputs:
  tables: [equilibria]
