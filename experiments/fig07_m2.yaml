# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig07_m2
title: "Period maps, in and out of phase, alpha = pi/6 (model 2 companion)"
paper_figure: "7"
caption: "Two-parameter bifurcation diagrams obtained when the current sources are a) in phase and b) out of phase in the plane (Im1 = Im2, f) and for alpha = pi/6 rad."
compose:
  panels: [fig07a_m2, fig07b_m2]
  columns: 2
  no_oscillation_grows_with_alpha: [fig06a_m2, fig07a_m2]
render:
  height_mm: 80
