# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig01b
title: "The rig drawn from its parameters: close-up of the magnet between the coils"
paper_figure: "1b"
caption: "Close-up of the magnet and the two coils (windings, cores) with the sign and size of each coil current."
note: "Same pose and currents as fig01a. The ring at each coil face and the arrow on its axis show the current: vermillion, arrow out of the face: i > 0, the coil repels the magnet; blue, arrow into the face: i < 0, it attracts."
model: 1
parameters: {preset: paper}
drive: {kind: constant, current_1_a: 1.5, current_2_a: -0.8}
analysis: {kind: rig_view, theta_rad: 0.35}
render:
  figure: rig_view
  width_mm: 85
  height_mm: 95
  scene: {focus: coil_1, azimuth_deg: -35, elevation_deg: 15}
