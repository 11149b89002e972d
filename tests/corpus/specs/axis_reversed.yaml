id: axis-reversed
model: 2
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}
analysis: {kind: period_map, frequency_hz: {from: 2, to: 1, count: 2}}
