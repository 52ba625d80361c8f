# Pilot H: E (Box2D, the `original` preset, a fixed 60 s window) cut in 6 parts instead of
# 3: fitness = 6 x the worst 10 s part's eq. 6, so the pace must hold every 10 s (about 5
# CPG periods), not just on average over 20 s
fitness: {seconds: 60.0, windows: 6}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
