# yaml-language-server: $schema=../schemas/spec.schema.json
id: fit_ac_m1
title: "The coil torque of model 1 (sigma, epsilon) from two AC runs of the rig"
note: "Mechanics from fit_decay. The rig's magnet is model 1's charge law averaged over its width, with coils off their nominal angles: neither model is the rig."
model: 1
parameters: {preset: paper, from_fit: fit_decay}
analysis:
  kind: fit
  logs: [{experiment: fig18b, runs: [0]}, {experiment: fig21b}]
  free: [sigma, epsilon, alpha_1, alpha_2]
render: {figure: [fit_trace, fit_residual], width_mm: 170, height_mm: 60}
