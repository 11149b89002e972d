id: logs-table-no-format
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{file: ../logs/table_valid.csv}]}
render: {enabled: false}
