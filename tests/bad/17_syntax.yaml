# expect 2: 17_syntax.yaml:3:9: YAML syntax error
solver: {time_step: 1.0e-4
material: [
