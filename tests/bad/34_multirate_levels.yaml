# expect 2: solver.multirate_levels: 11 is not allowed (an integer from 0 to 10)
solver: {method: soft, multirate_levels: 11}
