id: fit-model-hb
model: hb
analysis: {kind: fit, logs: [{experiment: rig}], free: [beta]}
