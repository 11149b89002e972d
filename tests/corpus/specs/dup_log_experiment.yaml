id: dup-log-experiment
model: 2
analysis: {kind: fit, logs: [{experiment: rig}, {experiment: rig, runs: [1]}], free: [beta]}
