id: unknown-key-typo
model: 1
parameters: {alpah_rad: pi/6}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: equilibria}
