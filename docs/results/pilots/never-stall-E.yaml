# Pilot E: A (a fixed 60 s window cut in 3 parts) on the paper's own physics: Box2D and the
# original program's settings (the `original` preset)
fitness: {seconds: 60.0, windows: 3}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
