# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig19
title: "Model 1, experiment and model 2: Im = 1.5 A, f = 4.0 Hz, in phase"
paper_figure: "19"
caption: "Phase portraits for Im1 = Im2 = 1.5 A, f = 4.0 Hz, phi = 0 (in phase), alpha = pi/6, initial states (+-0.57, +-8.14): model 1 (a), experiment (b), model 2 (c)."
note: "Top: model 1 (a), the virtual rig (b), model 2 (c) with the paper's parameters; bottom: models 1 (d) and 2 (e) with the parameters fitted to the rig's logs."
compose:
  panels: [fig19a, fig19b, fig19c, fig19a_fit, fig19c_fit]
  columns: 3
  experiment_agreement: {experiment: fig19b, models: [fig19a, fig19c, fig19a_fit, fig19c_fit]}
render: {width_mm: 180, height_mm: 140}
