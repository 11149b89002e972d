# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig14_caption_m2
title: "Bifurcation diagrams versus Im at f = 1.8 Hz (caption reading of Figs 14 and 15) (model 2)"
paper_figure: "14, 15 (caption) (model 2)"
caption: "Bifurcation diagrams as a function of the amplitude Im1 = Im2 and plotted for different values of alpha: a) alpha = pi/10 rad and b) alpha = pi/8 rad."
note: "Figs 14 and 15 share this caption; their text describes a phase portrait and a spectrum instead (fig14_text, fig15_text). docs/model.md §3.4."
compose:
  panels: [fig14_caption_a_m2:maxima, fig14_caption_b_m2:maxima, fig14_caption_a_m2:lyapunov, fig14_caption_b_m2:lyapunov]
  columns: 2
render: {width_mm: 160, height_mm: 115}
