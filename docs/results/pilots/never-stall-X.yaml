# Pilot X: W with the paper's state mutation, a uniform step in +-0.1 (the original's
# moves a state by 1 % of itself, so the states barely move once the population has
# settled; state spread under 0.001 by generation 60 in S's 2-segment runs)
fitness: {seconds: 120.0, windows: 4}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2, drive: servo, servo_gain: 10.0,
       servo_span: 150.0}
ga: {crossover: original, mutation: paper, mutation_rate: 0.05, mutation_range: 0.1,
     state_grid: 0.001}
