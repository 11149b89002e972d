id: logs-file-dev-null
model: 2
analysis: {kind: fit, logs: [{file: /dev/null}], free: [beta]}
