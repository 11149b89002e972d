id: logs-table-delimiter-bogus
model: 2
analysis: {kind: fit, logs: [{file: ../logs/table_valid.csv, table: {time: t, angle: angle, counts_per_rev: 4000, delimiter: pipe}}], free: [beta]}
