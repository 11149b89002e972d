# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig20
title: "Model 1, experiment and model 2: Im = 1.0 A, f = 3.5 Hz, out of phase"
paper_figure: "20"
caption: "Phase portraits for Im1 = Im2 = 1.0 A, f = 3.5 Hz, phi = pi (out of phase), alpha = pi/6, initial states (+-0.57, +-8.14) and (0, 5.0): model 1 (a), experiment (b), model 2 (c)."
note: "Top: model 1 (a), the virtual rig (b), model 2 (c) with the paper's parameters; bottom: models 1 (d) and 2 (e) with the parameters fitted to the rig's logs."
compose:
  panels: [fig20a, fig20b, fig20c, fig20a_fit, fig20c_fit]
  columns: 3
  experiment_agreement: {experiment: fig20b, models: [fig20a, fig20c, fig20a_fit, fig20c_fit]}
render: {width_mm: 180, height_mm: 140}
