id: dup-runs
model: 2
analysis: {kind: fit, logs: [{experiment: rig, runs: [0, 1, 0]}], free: [beta]}
