# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig12_columns
title: "Model 1, experiment and model 2: Phase portrait and spectrum, f = 2 Hz, Im = 0.4 A, out of phase, alpha = pi/10"
paper_figure: "12"
caption: "a) Phase portrait of the system when f = 2.0 Hz, Im1 = Im2 = 400 mA, phi = pi rad and alpha = pi/10 rad. b) Corresponding frequency spectrum of angular displacement."
note: "Model 1 (fig12), the virtual rig (fig12_exp) and model 2 (fig12_m2) from the same initial state (phase portraits left, spectra right), with the agreement of each model with the experiment."
compose:
  panels: [fig12, fig12:spectrum, fig12_exp, fig12_exp:spectrum, fig12_m2, fig12_m2:spectrum]
  columns: 2
  experiment_agreement: {experiment: fig12_exp, models: [fig12, fig12_m2]}
render: {width_mm: 175, height_mm: 165}
