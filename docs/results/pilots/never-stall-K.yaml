# Pilot K: G (Box2D, the `original` preset, 30 s parts) judged on five minutes instead of
# two: 300 s cut in 10 parts, fitness = 10 x the worst 30 s part's eq. 6, since every G run
# held its pace for as long as it was judged (2.5 times G's cost)
fitness: {seconds: 300.0, windows: 10}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
