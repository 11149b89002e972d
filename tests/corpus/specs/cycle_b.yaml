id: cycle-b
compose: {panels: [cycle-a]}
