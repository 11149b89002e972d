# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig10_columns
title: "Model 1, experiment and model 2: Phase portrait and spectrum, f = 1.8 Hz, Im = 1 A, in phase, alpha = pi/10"
paper_figure: "10"
caption: "a) Phase portrait of the system when f = 1.8 Hz, Im1 = Im2 = 1 A, phi = 0 rad and alpha = pi/10 rad. b) Corresponding frequency spectrum of angular displacement."
note: "Model 1 (fig10), the virtual rig (fig10_exp) and model 2 (fig10_m2) from the same initial state (phase portraits left, spectra right), with the agreement of each model with the experiment."
compose:
  panels: [fig10, fig10:spectrum, fig10_exp, fig10_exp:spectrum, fig10_m2, fig10_m2:spectrum]
  columns: 2
  experiment_agreement: {experiment: fig10_exp, models: [fig10, fig10_m2]}
render: {width_mm: 175, height_mm: 165}
