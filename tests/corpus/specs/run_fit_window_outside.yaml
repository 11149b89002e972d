id: run-fit-window-outside
model: 2
analysis: {kind: fit, logs: [{file: ../logs/csv_valid_tail.csv}], free: [beta], window_s: [100, 200]}
render: {enabled: false}
