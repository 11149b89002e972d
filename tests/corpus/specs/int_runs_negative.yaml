id: int-runs-negative
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{experiment: rig-decay, runs: [-1]}]}
