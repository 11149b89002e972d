id: cycle-a
compose: {panels: [cycle-b]}
