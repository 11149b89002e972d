# yaml-language-server: $schema=../schemas/spec.schema.json
id: fit_ramp_m2
title: "The coil torque of model 2 (a, b) from the rig's quasi-static ramp of coil 1"
note: "Mechanics from fit_decay. The rig's magnet is model 1's charge law averaged over its width, with coils off their nominal angles: neither model is the rig. The fit starts from b = 0.1 rad^2, not the table's 0.01818: at rest (theta = 0, 0.52 rad from coil 1) the table's Gaussian torque is exp(-15) of its peak, so the fit has no gradient in a and b there and stops at its bounds with the encoder offset moved instead (-0.147 rad, rank-deficient covariance). From the wider start the Gaussian reaches the rest position and the fit finds an interior optimum."
model: 2
parameters: {preset: paper, from_fit: fit_decay, b_rad2: 0.1}
analysis:
  kind: fit
  logs: [{experiment: rig_ramp}]
  free: [a, b]
render: {figure: [fit_trace, fit_residual], width_mm: 170, height_mm: 60}
