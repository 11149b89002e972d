# yaml-language-server: $schema=../schemas/spec.schema.json
id: fit_ac_m1_model
title: "fit_ac_m1's fit, to logs of the model itself"
note: "The control of fit_ac_m1: the same free parameters fitted to two AC runs of the rig reduced to model 1 (rig_ac_model_a, rig_ac_model_b), mechanics from fit_decay_model. Here the model is exact, so its misses against the truth are estimation error alone."
model: 1
parameters: {preset: paper, from_fit: fit_decay_model}
analysis:
  kind: fit
  logs: [{experiment: rig_ac_model_a}, {experiment: rig_ac_model_b}]
  free: [sigma, epsilon, alpha_1, alpha_2]
render: {figure: [fit_trace, fit_residual], width_mm: 170, height_mm: 60}
