id: run-log-malformed
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{file: ../logs/csv_no_magic.csv}]}
render: {enabled: false}
