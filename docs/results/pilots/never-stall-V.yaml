# Pilot V: S (G with the servo drive) at twice the gain, servo_gain 20: each joint follows
# its target twice as fast (a 0.05 s time constant), for the speed S's 2-segment runs lack
# against Table 3 (172.8 against 185 at 60 s)
fitness: {seconds: 120.0, windows: 4}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2, drive: servo, servo_gain: 20.0,
       servo_span: 150.0}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
