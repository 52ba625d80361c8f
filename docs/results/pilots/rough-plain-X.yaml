# Rough ground without feedback, with pilot X's search (mutation rate 0.05, the paper's
# state mutation +-0.1): rough-plain (Box2D, the `original` preset, a 60 s window in 3
# parts, bumps up to 1.0, about 8 long) otherwise; the pair of rough-servo-X
fitness: {seconds: 60.0, windows: 3}
world: {terrain: rough, rough_amplitude: 1.0, rough_wavelength: 8.0}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: paper, mutation_rate: 0.05, mutation_range: 0.1,
     state_grid: 0.001}
