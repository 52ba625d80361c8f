# Rough-terrain pilot, third round: Box2D and the `original` preset (as never-stall pilot
# E), a fixed 60 s window cut in 3 parts, rough ground (bumps up to 1.0, about 8 long),
# a new one each generation (world.terrain_draw: random);
# feedback: events
fitness: {seconds: 60.0, windows: 3}
world: {terrain: rough, rough_amplitude: 1.0, rough_wavelength: 8.0, terrain_draw: random}
cpg: {m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3, feedback_tau: 0.1}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
