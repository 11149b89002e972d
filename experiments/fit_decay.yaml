# yaml-language-server: $schema=../schemas/spec.schema.json
id: fit_decay
title: "Mechanics from the rig's free decays"
note: "Zero current: models 1 and 2 coincide; model 2 is fitted. J is fixed at the table's value (with J free every torque scales with it)."
model: 2
parameters: {preset: paper}
analysis:
  kind: fit
  logs: [{experiment: rig_decay}]
  free: [beta, C, gamma, Mc, Ms, vs, chi]
  segment_s: 1.0
render: {figure: [fit_trace, fit_residual], width_mm: 170, height_mm: 60}
