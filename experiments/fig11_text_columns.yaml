# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig11_text_columns
title: "Model 1, experiment and model 2: Phase portrait and spectrum, f = 2 Hz, Im = 1 A, out of phase, alpha = pi/8 (text)"
paper_figure: "11"
caption: "a) Phase portrait of the system when f = 2.0 Hz, Im1 = Im2 = 1 A, phi = pi rad and alpha = pi/10 rad. b) Corresponding frequency spectrum of angular displacement."
note: "Model 1 (fig11_text), the virtual rig (fig11_text_exp) and model 2 (fig11_text_m2) from the same initial state (phase portraits left, spectra right), with the agreement of each model with the experiment."
compose:
  panels: [fig11_text, fig11_text:spectrum, fig11_text_exp, fig11_text_exp:spectrum, fig11_text_m2, fig11_text_m2:spectrum]
  columns: 2
  experiment_agreement: {experiment: fig11_text_exp, models: [fig11_text, fig11_text_m2]}
render: {width_mm: 175, height_mm: 165}
