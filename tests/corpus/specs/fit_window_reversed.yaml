id: fit-window-reversed
model: 2
analysis: {kind: fit, logs: [{experiment: rig-decay}], free: [beta], window_s: [5, 2]}
