# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig07b_exp
title: "Experiment (virtual rig): period map over (Im1 = Im2, f), out of phase, alpha = pi/6, measured by stepped-sine rows"
paper_figure: "7b"
caption: "Two-parameter bifurcation diagrams obtained when the current sources are a) in phase and b) out of phase in the plane (Im1 = Im2, f) and for alpha = pi/6 rad."
note: "The virtual rig (docs/model.md §6) in one continuous run: at each of 9 values of Im1 = Im2 from 0.1 to 2.5 A (the supply's range) the drive frequency stepped from 0.5 to 10 Hz and back (20 values, each held 12 s, then 16 periods read), as a rig owner would measure a map; classes from the encoder log alone, rising (left) and falling (right), grey where the two differ. Compared cell by cell with fig07b (model 1) and fig07b_m2 (model 2), and claims 5-7 read on the rising map. A real rig's log following the same protocol replaces the rig with logs: [{file: map.csv}]."
model: 1
parameters:
  preset: paper
  alpha_rad: pi/6
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1, phase_rad: pi}
analysis:
  kind: stepped_sine_map
  frequency_hz: {from: 0.5, to: 10, count: 20}
  amplitude_a: {from: 0.1, to: 2.5, count: 9}
  settle_s: 12
  sample_periods: 16
  initial_state: [0.57, 5.0]
  rig: {seed: 2702, write_lvm: false}
  models: [fig07b, fig07b_m2]
  claims: {small_amplitude_a: 0.1, sensitive_above_hz: 4}
render:
  figure: [sine_map_up, sine_map_down]
  width_mm: 160
  height_mm: 80
