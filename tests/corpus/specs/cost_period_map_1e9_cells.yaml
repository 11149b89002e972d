id: cost-period-map-1e9-cells
model: 2
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}
analysis: {kind: period_map, frequency_hz: {from: 1, to: 2, count: 100000}, amplitude_a: {from: 0, to: 1, count: 10000}}
