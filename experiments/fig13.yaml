# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig13
title: "Amplitude theta_m versus Im at f = 1.8 Hz: alpha = pi/10 (a), pi/8 (b)"
paper_figure: "13"
caption: "Amplitude of angle theta_m versus the magnitudes Im1 = Im2 of the current sources for f = 1.8 Hz and phi = 0 rad. a) alpha = pi/10 rad and b) alpha = pi/8 rad. The curves with solid lines correspond to analytical results, while the curves with dashed lines are obtained numerically."
compose:
  panels: [fig13a, fig13b]
  columns: 2
render: {width_mm: 160, height_mm: 70}
