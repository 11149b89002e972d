# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig06_exp
title: "Period maps measured by stepped-sine rows (virtual rig), in phase (top) and out of phase (bottom), alpha = pi/10"
paper_figure: "6"
caption: "Two-parameter bifurcation diagrams obtained when the current sources are a) in phase and b) out of phase in the plane (Im1 = Im2, f) and for alpha = pi/10 rad."
note: "The experiment's maps (fig06a_exp, fig06b_exp): rising f (left) and falling f (right) at each of 9 rows of Im, classes read from the rig's log; grey where the two directions differ."
compose:
  panels: [fig06a_exp:sine_map_up, fig06a_exp:sine_map_down, fig06b_exp:sine_map_up, fig06b_exp:sine_map_down]
  columns: 2
render: {width_mm: 160, height_mm: 160}
