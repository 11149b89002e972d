id: empty-logs
model: 2
analysis: {kind: fit, logs: [], free: [beta]}
