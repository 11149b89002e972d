# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig18
title: "Model 1, experiment and model 2: Im = 0.5 A, f = 3.0 Hz, in phase"
paper_figure: "18"
caption: "Phase portraits for Im1 = Im2 = 0.5 A, f = 3.0 Hz, phi = 0 (in phase), alpha = pi/6, initial states (0.57, 8.14), (0.0, 0.14), (0.232, -9.968): model 1 (a), experiment (b), model 2 (c)."
note: "Top: model 1 (a), the virtual rig (b), model 2 (c) with the paper's parameters; bottom: models 1 (d) and 2 (e) with the parameters fitted to the rig's logs."
compose:
  panels: [fig18a, fig18b, fig18c, fig18a_fit, fig18c_fit]
  columns: 3
  experiment_agreement: {experiment: fig18b, models: [fig18a, fig18c, fig18a_fit, fig18c_fit]}
render: {width_mm: 180, height_mm: 125}
