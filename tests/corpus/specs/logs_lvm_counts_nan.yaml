id: logs-lvm-counts-nan
model: 2
analysis: {kind: fit, logs: [{file: ../logs/lvm_valid_tail.lvm, lvm: {angle: Encoder, counts_per_rev: .nan}}], free: [beta]}
