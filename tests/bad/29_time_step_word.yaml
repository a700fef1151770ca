# expect 2: 29_time_step_word.yaml:3:21: solver.time_step: 'fast' is not allowed (a number of seconds > 0, or auto)
# the message offers auto without promising it for every method (whether auto is allowed is the check's to say)
solver: {time_step: fast}
