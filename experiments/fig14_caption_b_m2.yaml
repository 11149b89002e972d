# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig14_caption_b_m2
title: "Bifurcation diagram versus Im at f = 1.8 Hz, alpha = pi/8 (caption reading; model 2 companion)"
paper_figure: "14b (caption, model 2)"
caption: "Bifurcation diagrams as a function of the amplitude Im1 = Im2 and plotted for different values of alpha: a) alpha = pi/10 rad and b) alpha = pi/8 rad."
note: "Caption reading of Figs 14-15 (docs/model.md §3.4), alpha = pi/8."
model: 2
parameters:
  preset: paper
  alpha_rad: pi/8
drive:
  kind: sine
  amplitude_1_a: 1
  amplitude_2_a: 1
  frequency_hz: 1.8
  phase_rad: 0
solver:
  method: arkode-erk
  rtol: 1e-8
  atol: 1e-10
analysis:
  kind: bifurcation
  parameter: amplitude_a
  from: 0.02
  to: 2
  count: 1000
  initial_state: [0.57, 5.0]
  branches: [fixed, up]
  transient_periods: 200
  sample_periods: 32
  lyapunov_periods: 32
  check_by_shooting: true
render:
  figure: [maxima, lyapunov]
  width_mm: 160
  height_mm: 60
