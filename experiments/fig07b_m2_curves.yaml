# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig07b_m2_curves
title: "Folds and period doublings over the period map of Fig 7b (out of phase, alpha = pi/6) (model 2)"
paper_figure: ""
note: "Beyond the paper: two-parameter continuation. Each seed is a periodic orbit that model 2's map fig07b_m2 shows as a band of one class (found by Newton shooting from the map's initial state (0.57, 5.0) after 300 periods), continued in f at the seed's Im; each fold and period doubling located on that branch is followed over (Im, f) as a solution curve of (P^n(x) - x, det(M -+ I)) = 0. Drawn over fig07b's map; the summary says how often a curve separates two classes of the map and how many of the map's class boundaries lie near a curve."
model: 2
parameters:
  preset: paper
  alpha_rad: pi/6
drive:
  kind: sine
  amplitude_1_a: 1
  amplitude_2_a: 1
  frequency_hz: 2
  phase_rad: pi
solver:
  method: arkode-erk
  rtol: 1e-8
  atol: 1e-10
analysis:
  kind: bifurcation_curves
  frequency_hz: {from: 0.2, to: 10}
  amplitude_a: {from: 0, to: 5}
  seeds:
    - {frequency_hz: 3.4, amplitude_a: 4.9, period: 1}
    - {frequency_hz: 3.6, amplitude_a: 3.62, period: 1}
    - {frequency_hz: 3.4, amplitude_a: 0.3, period: 2}
  initial_state: [0.57, 5.0]
  transient_periods: 300
  max_step: 0.1
  max_points: 300
  curve_max_step: 0.5
  curve_max_points: 250
  max_curves: 12
  over: fig07b_m2
render:
  width_mm: 150
  height_mm: 120
