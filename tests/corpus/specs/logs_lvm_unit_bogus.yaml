id: logs-lvm-unit-bogus
model: 2
analysis: {kind: fit, logs: [{file: ../logs/lvm_valid_tail.lvm, lvm: {angle: Encoder, angle_unit: grad}}], free: [beta]}
