# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig14_caption_exp
title: "Experiment for the caption reading of Figs 14-15: maxima of theta against Im at 1.8 Hz, stepped up and down"
paper_figure: "14 (caption, experiment)"
caption: "Bifurcation diagrams as a function of the amplitude Im1 = Im2 and plotted for different values of alpha: a) alpha = pi/10 rad and b) alpha = pi/8 rad."
note: "The caption reading of Figs 14-15 is a diagram of the maxima of theta against Im at f = 1.8 Hz, in phase: exactly what the stepped-amplitude runs of fig13a_exp (alpha = pi/10, top) and fig13b_exp (alpha = pi/8, bottom) measure, rising Im (left) and falling (right), with models 1 and 2 through the same protocol. Their hysteresis gives claim 8 from the experiment; the models' diagrams are fig14_caption_a and fig14_caption_b."
compose:
  panels: [fig13a_exp:maxima_up, fig13a_exp:maxima_down, fig13b_exp:maxima_up, fig13b_exp:maxima_down]
  columns: 2
render: {width_mm: 160, height_mm: 115}
