id: utf8-latin1-log-path
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{file: müller.csv}]}
