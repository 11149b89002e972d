id: logs-table-counts-without-cpr
model: 2
analysis: {kind: fit, logs: [{file: ../logs/table_valid.csv, table: {time: t, angle: angle}}], free: [beta]}
