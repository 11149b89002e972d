id: logs-table-on-lvm
model: 2
analysis: {kind: fit, logs: [{file: ../logs/lvm_valid_tail.lvm, table: {time: t, angle: angle, counts_per_rev: 4000}}], free: [beta]}
