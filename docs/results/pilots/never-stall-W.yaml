# Pilot W: S with five times the mutation rate (0.05): at 2 segments S's GA settles by
# generation 45-60 (weight diversity 0.01, state spread under 0.001 in history.csv), each
# child of 32 genes mutating 0.32 of them; W mutates 1.6, to keep the search open
fitness: {seconds: 120.0, windows: 4}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2, drive: servo, servo_gain: 10.0,
       servo_span: 150.0}
ga: {crossover: original, mutation: original, mutation_rate: 0.05, mutation_range: 0.01,
     state_grid: 0.001}
