# Rough ground with the servo drive and pilot X's search (mutation rate 0.05, the paper's
# state mutation +-0.1): rough-servo otherwise; the pair of rough-plain-X
fitness: {seconds: 60.0, windows: 3}
world: {terrain: rough, rough_amplitude: 1.0, rough_wavelength: 8.0}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2, drive: servo, servo_gain: 10.0,
       servo_span: 150.0}
ga: {crossover: original, mutation: paper, mutation_rate: 0.05, mutation_range: 0.1,
     state_grid: 0.001}
