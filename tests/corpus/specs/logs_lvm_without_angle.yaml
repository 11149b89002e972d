id: logs-lvm-without-angle
model: 2
analysis: {kind: fit, logs: [{file: ../logs/lvm_valid_tail.lvm}], free: [beta]}
