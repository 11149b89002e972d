# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig16
title: "The experimental rig and its measurement chain"
paper_figure: "16"
caption: "Experimental rig (photo) and the signal-flow diagram: LabVIEW commands through an NI DAQ card and OPA541 voltage-to-current amplifiers to the coils; the HEDS-6140 encoder read back through the DAQ card."
note: "The paper's photo is not available. (a) renders the rig from Table 1 at rest with both coils off; (b) draws the measurement chain of docs/model.md §6. The report's experimental data come from the virtual rig (magpend rig), which simulates this chain and writes logs in the same formats."
model: 1
parameters: {preset: paper}
drive: {kind: constant, current_1_a: 0, current_2_a: 0}
analysis: {kind: rig_view, theta_rad: 0}
render:
  figure: [rig_view, signal_flow]
  width_mm: 180
  height_mm: 80
  title: "the rig at rest, coils off"
  scene: {azimuth_deg: -32, elevation_deg: 10}
