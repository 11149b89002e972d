id: empty-free
model: 2
analysis: {kind: fit, logs: [{experiment: rig-decay}], free: []}
