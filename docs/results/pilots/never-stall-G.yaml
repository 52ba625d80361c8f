# Pilot G: E (Box2D, the `original` preset) with a window twice as long: 120 s cut in 4
# parts, fitness = 4 x the worst 30 s part's eq. 6
fitness: {seconds: 120.0, windows: 4}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
