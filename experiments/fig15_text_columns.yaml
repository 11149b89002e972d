# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig15_text_columns
title: "Model 1, experiment and model 2: Phase portrait and spectrum, f = 1.8 Hz, Im = 0.2 A, in phase, alpha = pi/8 (text reading)"
paper_figure: "15"
caption: "Bifurcation diagrams as a function of the amplitude Im1 = Im2 and plotted for different values of alpha: a) alpha = pi/10 rad and b) alpha = pi/8 rad."
note: "Model 1 (fig15_text), the virtual rig (fig15_text_exp) and model 2 (fig15_text_m2) from the same initial state (phase portraits left, spectra right), with the agreement of each model with the experiment."
compose:
  panels: [fig15_text, fig15_text:spectrum, fig15_text_exp, fig15_text_exp:spectrum, fig15_text_m2, fig15_text_m2:spectrum]
  columns: 2
  experiment_agreement: {experiment: fig15_text_exp, models: [fig15_text, fig15_text_m2]}
render: {width_mm: 175, height_mm: 165}
