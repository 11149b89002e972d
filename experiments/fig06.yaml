# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig06
title: "Period maps, in and out of phase, alpha = pi/10"
paper_figure: "6"
caption: "Two-parameter bifurcation diagrams obtained when the current sources are a) in phase and b) out of phase in the plane (Im1 = Im2, f) and for alpha = pi/10 rad."
compose:
  panels: [fig06a, fig06b]
  columns: 2
render:
  height_mm: 80
