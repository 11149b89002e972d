# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig09b_columns
title: "Model 1, experiment and model 2: Four initial states at f = 1.35 Hz, Im = 1 A, out of phase, alpha = pi/10"
paper_figure: "9"
caption: "Phase portraits illustrating the multistability of the system for parameters: f = 1.35 Hz, alpha = pi/10 rad and Im1 = Im2 = 1.0 A. Subfigure a) is obtained for in-phase (phi = 0 rad) coil currents, while b) corresponds to out of phase (phi = pi rad) coil currents."
note: "Model 1 (fig09b), the virtual rig (fig09b_exp) and model 2 (fig09b_m2) from the same initial states, with the agreement of each model with the experiment."
compose:
  panels: [fig09b, fig09b_exp, fig09b_m2]
  columns: 3
  experiment_agreement: {experiment: fig09b_exp, models: [fig09b, fig09b_m2]}
render: {width_mm: 180, height_mm: 70}
