id: run-rig-not-run
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{experiment: no-such-rig}]}
render: {enabled: false}
