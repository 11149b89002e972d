# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig02b
title: "Equilibrium positions versus I2, I1 = +1 A"
paper_figure: "2b"
caption: "Location of the equilibrium points obtained for alpha = pi/6 rad, and b) for I1 = 1.0 A."
note: "Newton-Raphson roots of Eq. (10) beside the approximate roots of Eq. (13)."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/6
  sigma_nm_per_a: fit
drive:
  kind: constant
  current_1_a: 1
  current_2_a: 0
analysis:
  kind: equilibrium_sweep
  parameter: current_2_a
  from_a: -2.5
  to_a: 2.5
  count: 501
outputs:
  tables: [equilibria, approximate_roots]
