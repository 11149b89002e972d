# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig05a_m2
title: "Basins of attraction, I1 = -1 A, I2 = -1 A (model 2 companion)"
paper_figure: "5a"
caption: "Basins of attraction of the stationary solutions for different values of the currents I1 and I2 and for alpha = pi/6 rad: a) I1 = I2 = -1.0 A; b) I1 = -I2 = -1.0 A; c) I1 = -I2 = 1.0 A; d) I1 = I2 = 1.0 A."
note: "The paper states no grid, time limit or method. Grid 1000 x 1000 over theta0 in [-pi, pi], theta-dot0 in [-10, 10] rad/s (cell centres); Dormand-Prince 5(4) with a step per trajectory at rtol = atol = 1e-7, the capture test every 0.1 s of simulated time (kernel_method: rk4 gives fixed-step RK4 at step_s); a cell is labelled when its energy falls below the lower barrier of the well it is in (exact: the energy never increases with constant currents), or 'none' after 60 s."
model: 2
parameters:
  preset: paper
  alpha_rad: pi/6
drive:
  kind: constant
  current_1_a: -1
  current_2_a: -1
analysis:
  kind: basins
  theta_rad: {from: -pi, to: pi, count: 1000}
  velocity_rad_per_s: {from: -10, to: 10, count: 1000}
  kernel_method: dopri5
  kernel_rtol: 1e-7
  kernel_atol: 1e-7
  check_interval_s: 0.1
  max_time_s: 60
  exit_check_sample: 200
  reference_sample: 64
render:
  width_mm: 90
  height_mm: 70
