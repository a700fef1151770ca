# expect 2: 20_viscous_damping.yaml:2:41: solver.viscous_damping: 1.5 is not allowed (a fraction of critical in [0, 1))
solver: {method: soft, viscous_damping: 1.5}
