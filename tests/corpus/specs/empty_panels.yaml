id: empty-panels
compose: {panels: []}
