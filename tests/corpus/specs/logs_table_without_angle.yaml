id: logs-table-without-angle
model: 2
analysis: {kind: fit, logs: [{file: ../logs/table_valid.csv, table: {time: t, counts_per_rev: 4000}}], free: [beta]}
