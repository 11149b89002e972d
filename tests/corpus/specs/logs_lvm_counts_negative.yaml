id: logs-lvm-counts-negative
model: 2
analysis: {kind: fit, logs: [{file: ../logs/lvm_valid_tail.lvm, lvm: {angle: Encoder, counts_per_rev: -4000}}], free: [beta]}
