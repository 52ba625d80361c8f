# Rough ground with the servo drive (body.drive: servo, pilot S's gain and span): rough-plain
# (Box2D, the `original` preset, a 60 s window in 3 parts, bumps up to 1.0, about 8 long)
# with each joint pulled towards the angle its CPG's output names: a feedback of the joint's
# own angle into its motor, not into the CPGs
fitness: {seconds: 60.0, windows: 3}
world: {terrain: rough, rough_amplitude: 1.0, rough_wavelength: 8.0}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2, drive: servo, servo_gain: 10.0,
       servo_span: 150.0}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
