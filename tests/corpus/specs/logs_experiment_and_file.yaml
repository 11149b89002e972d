id: logs-experiment-and-file
model: 2
analysis: {kind: fit, logs: [{experiment: rig, file: x.csv}], free: [beta]}
