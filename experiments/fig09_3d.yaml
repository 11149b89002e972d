# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig09_3d
title: "Fig 9's attractors lifted onto the drive phase: in phase (a) and out of phase (b)"
paper_figure: "9"
caption: "The coexisting responses of Fig 9 (f = 1.35 Hz, Im = 1 A, alpha = pi/10) drawn in the extended phase space (theta, theta-dot, omega t mod 2 pi) as a torus; the stroboscopic section omega t = 0 is the translucent plane."
compose:
  panels: ["fig09a:attractor_3d", "fig09b:attractor_3d"]
  columns: 2
render: {width_mm: 170, height_mm: 80}
