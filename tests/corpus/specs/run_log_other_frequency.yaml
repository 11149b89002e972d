id: run-log-other-frequency
model: 1
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 2}
analysis: {kind: logs, logs: [{file: ../logs/csv_valid_sine.csv}]}
render: {enabled: false}
