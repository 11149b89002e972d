id: logs-file-dev-zero
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{file: /dev/zero}]}
