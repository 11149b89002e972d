id: empty-runs
model: 2
analysis: {kind: fit, logs: [{experiment: rig, runs: []}], free: [beta]}
