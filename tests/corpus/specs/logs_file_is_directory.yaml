id: logs-file-is-directory
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{file: .}]}
