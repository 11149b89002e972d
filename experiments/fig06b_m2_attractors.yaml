# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig06b_m2_attractors
title: "Attractor map beside the period map over (Im1 = Im2, f), out of phase, alpha = pi/10 (model 2)"
paper_figure: ""
note: "Beyond the paper: model 2's Fig 6b map (out of phase) beside its attractor map, on a 40 x 51 grid (Im in steps of 0.1 A). The paper classifies after a fixed transient, so long chaotic transients count as chaos; here every cell still of class 11 (more than 10 or chaotic) after 300 periods goes on from the same initial state for up to 3000 transient periods (the early exit stops it once its strobe repeats) and is classified again. The cells that settle late are marked, and claims 5-7 are read on both maps."
model: 2
parameters:
  preset: paper
  alpha_rad: pi/10
drive:
  kind: sine
  amplitude_1_a: 1
  amplitude_2_a: 1
  frequency_hz: 1
  phase_rad: pi
analysis:
  kind: period_map
  frequency_hz: {from: 0.2, to: 10, count: 40}
  amplitude_a: {from: 0, to: 5, count: 51}
  initial_state: [0.57, 5.0]
  transient_periods: 300
  sample_periods: 64
  tolerance_rad: 1e-3
  steps_per_period: 64
  max_step_s: 1e-3
  sensitivity_sample: 60
  reference_sample: 12
  settle_cap_periods: 3000
  claims: {small_amplitude_a: 0.1, sensitive_above_hz: 4}
render:
  figure: [period_map, attractor_map]
  width_mm: 180
  height_mm: 85
