# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig04b_m2
title: "Potential U(theta), I1 = -1 A, I2 = 1 A (model 2 companion)"
paper_figure: "4b"
caption: "Shape of the potential U for different values of the coil currents I1, I2 and for alpha = pi/6 rad. b) I1 = -I2 = -1.0 A."
note: "Model 2 companion: the same analysis with the fitted torque of Eq. (9)."
model: 2
parameters:
  preset: paper
  alpha_rad: pi/6
drive:
  kind: constant
  current_1_a: -1
  current_2_a: 1
analysis:
  kind: potential
  theta_min_rad: -pi/2
  theta_max_rad: pi/2
  points: 4001
