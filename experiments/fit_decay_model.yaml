# yaml-language-server: $schema=../schemas/spec.schema.json
id: fit_decay_model
title: "fit_decay's fit, to logs of the model itself"
note: "The control of fit_decay: the same free parameters fitted to the rig reduced to model 1 (rig_decay_model). Here the model is exact, so its misses against the truth are estimation error alone, which the 95 % intervals should cover."
model: 2
parameters: {preset: paper}
analysis:
  kind: fit
  logs: [{experiment: rig_decay_model}]
  free: [beta, C, gamma, Mc, Ms, vs, chi]
  segment_s: 1.0
render: {figure: [fit_trace, fit_residual], width_mm: 170, height_mm: 60}
