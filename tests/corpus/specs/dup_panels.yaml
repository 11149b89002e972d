id: dup-panels
compose: {panels: [fig04a, fig04b, fig04a]}
