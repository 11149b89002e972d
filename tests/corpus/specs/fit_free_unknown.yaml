id: fit-free-unknown
model: 2
analysis: {kind: fit, logs: [{experiment: rig-decay}], free: [bogus]}
