# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig01a
title: "The rig drawn from its parameters: the whole pendulum and both coils"
paper_figure: "1a"
caption: "Schematic of the vertical pendulum with a magnet at its tip and two coils on axes at +alpha (coil 1, point B) and -alpha (coil 2, point C) below the pivot O."
note: "The paper's Fig 1 is an empty placeholder. This is the rig rendered in 3-D from Table 1 (l = 1.2 m, r = 0.1 m, alpha = pi/6) at theta = 0.35 rad with I1 = 1.5 A, I2 = -0.8 A: the magnet at distance l from O, each coil face at l + r on its axis, the geometry of the magnetic-charge model. Part sizes (magnet, coils) are drawn in proportion to r."
model: 1
parameters: {preset: paper}
drive: {kind: constant, current_1_a: 1.5, current_2_a: -0.8}
analysis: {kind: rig_view, theta_rad: 0.35}
render:
  figure: rig_view
  width_mm: 85
  height_mm: 95
