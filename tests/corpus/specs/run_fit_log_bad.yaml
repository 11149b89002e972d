id: run-fit-log-bad
model: 2
analysis: {kind: fit, logs: [{file: ../logs/csv_ragged_row.csv}], free: [beta]}
render: {enabled: false}
