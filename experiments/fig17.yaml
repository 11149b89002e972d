# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig17
title: "Model 1, experiment and model 2: Im = 1.5 A, f = 3.5 Hz, in phase"
paper_figure: "17"
caption: "Phase portraits for Im1 = Im2 = 1.5 A, f = 3.5 Hz, phi = 0 (in phase), alpha = pi/6, initial states (0.57, 8.14), (0.0, 0.14), (0.232, -9.968): model 1 (a), experiment (b), model 2 (c)."
note: "Top: model 1 (a), the virtual rig (b), model 2 (c) with the paper's parameters; bottom: models 1 (d) and 2 (e) with the parameters fitted to the rig's logs."
compose:
  panels: [fig17a, fig17b, fig17c, fig17a_fit, fig17c_fit]
  columns: 3
  experiment_agreement: {experiment: fig17b, models: [fig17a, fig17c, fig17a_fit, fig17c_fit]}
render: {width_mm: 180, height_mm: 125}
