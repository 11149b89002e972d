id: int-runs-3e9
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{experiment: rig-decay, runs: [3e9]}]}
