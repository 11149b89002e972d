id: rig-needs-model-1
model: 2
drive: {kind: constant}
analysis: {kind: rig}
