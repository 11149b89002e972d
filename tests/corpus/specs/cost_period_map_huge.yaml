id: cost-period-map-huge
model: 2
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}
analysis: {kind: period_map, frequency_hz: {from: 0.2, to: 10, count: 100000}, amplitude_a: {from: 0, to: 5, count: 100000}}
