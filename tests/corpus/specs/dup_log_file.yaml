id: dup-log-file
model: 2
analysis: {kind: fit, logs: [{file: ../logs/csv_valid_tail.csv}, {file: ../logs/csv_valid_tail.csv}], free: [beta]}
