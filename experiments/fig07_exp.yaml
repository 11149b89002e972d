# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig07_exp
title: "Period maps measured by stepped-sine rows (virtual rig), in phase (top) and out of phase (bottom), alpha = pi/6"
paper_figure: "7"
caption: "Two-parameter bifurcation diagrams obtained when the current sources are a) in phase and b) out of phase in the plane (Im1 = Im2, f) and for alpha = pi/6 rad."
note: "The experiment's maps (fig07a_exp, fig07b_exp): rising f (left) and falling f (right) at each of 9 rows of Im, classes read from the rig's log; grey where the two directions differ. Claim 5's second half from the measured in-phase maps at pi/10 and pi/6."
compose:
  panels: [fig07a_exp:sine_map_up, fig07a_exp:sine_map_down, fig07b_exp:sine_map_up, fig07b_exp:sine_map_down]
  columns: 2
  no_oscillation_grows_with_alpha: [fig06a_exp, fig07a_exp]
render: {width_mm: 160, height_mm: 160}
