id: int-runs-fraction
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{experiment: rig-decay, runs: [0.5]}]}
