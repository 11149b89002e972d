id: null-log-source
model: 2
analysis: {kind: fit, logs: [~], free: [beta]}
