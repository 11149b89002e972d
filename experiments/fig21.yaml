# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig21
title: "Model 1, experiment and model 2: Im = 0.5 A, f = 4.5 Hz, out of phase"
paper_figure: "21"
caption: "Phase portraits for Im1 = Im2 = 0.5 A, f = 4.5 Hz, phi = pi (out of phase), alpha = pi/6, initial states (1.6, 5.5): model 1 (a), experiment (b), model 2 (c)."
note: "Top: model 1 (a), the virtual rig (b), model 2 (c) with the paper's parameters; bottom: models 1 (d) and 2 (e) with the parameters fitted to the rig's logs."
compose:
  panels: [fig21a, fig21b, fig21c, fig21a_fit, fig21c_fit]
  columns: 3
  experiment_agreement: {experiment: fig21b, models: [fig21a, fig21c, fig21a_fit, fig21c_fit]}
render: {width_mm: 180, height_mm: 125}
