id: dup-agreement-models
compose: {panels: [a], experiment_agreement: {experiment: rig, models: [m1, m1]}}
