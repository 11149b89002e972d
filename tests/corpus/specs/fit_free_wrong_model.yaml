id: fit-free-wrong-model
model: 2
analysis: {kind: fit, logs: [{experiment: rig-decay}], free: [sigma]}
