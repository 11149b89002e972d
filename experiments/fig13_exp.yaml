# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig13_exp
title: "Stepped-amplitude sweeps of Im at f = 1.8 Hz: the experiment over the balance and both models"
paper_figure: "13"
caption: "Amplitude of angle theta_m versus the magnitudes Im1 = Im2 of the current sources for f = 1.8 Hz and phi = 0 rad. a) alpha = pi/10 rad and b) alpha = pi/8 rad. The curves with solid lines correspond to analytical results, while the curves with dashed lines are obtained numerically."
note: "The virtual rig's stepped-amplitude runs (fig13a_exp, alpha = pi/10; fig13b_exp, alpha = pi/8) read as measurements, over fig13a's and fig13b's balance curves and models 1 and 2 simulated through the same protocol."
compose:
  panels: [fig13a_exp, fig13b_exp]
  columns: 2
render: {width_mm: 160, height_mm: 75}
