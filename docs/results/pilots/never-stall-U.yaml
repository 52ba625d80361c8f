# Pilot U: S (G with the servo drive) at two thirds of the span, servo_span 100: larger
# targets (the evolved gaits' median |Output| of 157 names 83° instead of 70°), for the speed
# S's 2-segment runs lack against Table 3 (172.8 against 185 at 60 s)
fitness: {seconds: 120.0, windows: 4}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2, drive: servo, servo_gain: 10.0,
       servo_span: 100.0}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
