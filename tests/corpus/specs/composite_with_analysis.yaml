id: composite-with-analysis
compose: {panels: [a]}
analysis: {kind: equilibria}
