format: creepture-genome/2
segments: 4
weights:
- [-1, 1, 0, 0, 0, 0, 0, -1]
- [1, 0, 0, -1, 0, 0, 1, -1]
- [-1, -1, 0, 0, 0, -1, -1, -1]
- [-1, -1, -1, -1, 0, 1, -1, -1]
- [1, 1, -1, -1, 0, 1, -1, 1]
- [-1, 1, 0, -1, 0, 1, 0, 1]
- [0, 0, 1, 0, 0, -1, -1, 1]
- [-1, 1, 1, 0, -1, 0, 1, -1]
initial_state:
- [0.3870481508693744, -0.8399504455657938, 0.6857611419435115, -0.7477369645229002]
- [-0.45361675704815696, -0.029243934490406298, -0.3075859678486881, -0.6630337100202777]
- [0.5726126370243884, 0.6028013596795935, 0.9082326768496047, 0.9704067693287146]
- [-0.9818534953174758, -0.37993272419098373, -0.22473893276098117, 0.5975628624963796]
- [-0.5832567708221535, -0.12063024505818198, -0.1947746038581739, 0.4006819649260059]
- [0.839816128516859, -0.9959982933462919, -0.32045075745182916, -0.27619185267652036]
- [0.5458264316288803, 0.020888524229611877, 0.7225741722496177, -0.9771944475639451]
- [0.5705696668851401, -0.28783904928139, 0.820636156364017, 0.12226666905266953]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 100, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 8922514844421172322}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 34.11666666666667, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 30.0,
    scale: 2.638006839276991}
result: {fitness: 148.73677597314617, distance: 68.38175514296353, energy: 3147.5711658757605, generation: 97, seed: 8922514844421172322}
