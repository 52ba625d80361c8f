# Pilot T: S (G with the servo drive) at twice the span, servo_span 300: the target stays
# mostly inside the joint range, following the CPG's waveform rather than its sign
fitness: {seconds: 120.0, windows: 4}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2, drive: servo, servo_gain: 10.0,
       servo_span: 300.0}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
