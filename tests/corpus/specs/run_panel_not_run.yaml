id: run-panel-not-run
compose: {panels: [no-such-panel]}
