# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig07
title: "Period maps, in and out of phase, alpha = pi/6"
paper_figure: "7"
caption: "Two-parameter bifurcation diagrams obtained when the current sources are a) in phase and b) out of phase in the plane (Im1 = Im2, f) and for alpha = pi/6 rad."
compose:
  panels: [fig07a, fig07b]
  columns: 2
  no_oscillation_grows_with_alpha: [fig06a, fig07a]
render:
  height_mm: 80
