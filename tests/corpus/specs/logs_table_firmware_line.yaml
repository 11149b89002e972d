id: logs-table-firmware-line
model: 1
drive: {kind: constant}
analysis: {kind: logs, logs: [{file: ../logs/table_firmware_line.csv, table: {time: t, angle: angle, counts_per_rev: 4000}}]}
render: {enabled: false}
