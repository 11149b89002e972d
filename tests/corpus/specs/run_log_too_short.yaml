id: run-log-too-short
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{file: ../logs/csv_valid_tail.csv}], transient_s: 100}
render: {enabled: false}
