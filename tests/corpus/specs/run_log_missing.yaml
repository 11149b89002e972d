id: run-log-missing
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{file: nothere.csv}]}
render: {enabled: false}
