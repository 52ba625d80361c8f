# Pilot S: G (Box2D, the `original` preset, a 120 s window, worst of 4 parts) with the servo
# drive (body.drive: servo, beyond the paper): each joint pulled towards the angle its CPG's
# output names, so a drift of posture (docs/notebook.md, "Why a gait slows") is undone
fitness: {seconds: 120.0, windows: 4}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2, drive: servo, servo_gain: 10.0,
       servo_span: 150.0}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
