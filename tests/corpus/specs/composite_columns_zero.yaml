id: composite-columns-zero
compose: {panels: [a], columns: 0}
