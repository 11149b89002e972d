# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig03_m2
title: "Real parts of the Jacobian eigenvalues versus I2 (model 2 companion)"
paper_figure: "3"
caption: "Real parts of the eigenvalues of the corresponding Jacobian matrix obtained for alpha = pi/6 rad and a) for I1 = -1.5 A, b) for I1 = 1.5 A."
note: "Caption values I1 = -1.5, +1.5 A; the text says -1.0, +1.0 A (docs/model.md §3.5)."
compose:
  panels: [fig03a_m2, fig03b_m2]
  columns: 2
