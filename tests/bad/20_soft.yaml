# expect 2: solver.method: 'soft' is not implemented yet
solver: {method: soft}
