# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig03b_m2
title: "Real parts of the Jacobian eigenvalues versus I2, I1 = +1.5 A (model 2 companion)"
paper_figure: "3b"
caption: "Real parts of the eigenvalues of the corresponding Jacobian matrix obtained for alpha = pi/6 rad and b) for I1 = 1.5 A."
note: "Caption value I1 = +1.5 A; the text says +1.0 A, which fig02b's data covers (docs/model.md §3.5)."
model: 2
parameters:
  preset: paper
  alpha_rad: pi/6
drive:
  kind: constant
  current_1_a: 1.5
  current_2_a: 0
analysis:
  kind: equilibrium_sweep
  parameter: current_2_a
  from_a: -2.5
  to_a: 2.5
  count: 501
render:
  figure: eigenvalues
outputs:
  tables: [equilibria]
