# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig11_columns
title: "Model 1, experiment and model 2: Phase portrait and spectrum, f = 2 Hz, Im = 1 A, out of phase, alpha = pi/10 (caption)"
paper_figure: "11"
caption: "a) Phase portrait of the system when f = 2.0 Hz, Im1 = Im2 = 1 A, phi = pi rad and alpha = pi/10 rad. b) Corresponding frequency spectrum of angular displacement."
note: "Model 1 (fig11), the virtual rig (fig11_exp) and model 2 (fig11_m2) from the same initial state (phase portraits left, spectra right), with the agreement of each model with the experiment."
compose:
  panels: [fig11, fig11:spectrum, fig11_exp, fig11_exp:spectrum, fig11_m2, fig11_m2:spectrum]
  columns: 2
  experiment_agreement: {experiment: fig11_exp, models: [fig11, fig11_m2]}
render: {width_mm: 175, height_mm: 165}
