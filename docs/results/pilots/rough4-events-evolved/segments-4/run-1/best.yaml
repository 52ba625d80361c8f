format: creepture-genome/2
segments: 4
weights:
- [0, 0, 0, 0, -1, 0, 1, 0]
- [1, 1, 1, 0, -1, 1, 0, 0]
- [1, 1, 0, 1, -1, -1, -1, 1]
- [1, -1, -1, 0, 0, -1, -1, 1]
- [-1, 0, -1, 1, 1, 1, 1, 0]
- [1, -1, 0, 0, 0, -1, 1, 0]
- [1, 0, 0, -1, 0, -1, 1, 1]
- [0, 1, 0, 0, 0, 1, 1, 1]
initial_state:
- [0.086, 0.065, -0.905, 0.141]
- [-0.891, -0.233, -0.56, -0.915]
- [-0.978, -0.017, -0.754, -0.538]
- [-0.246, 0.593, 0.8395199999999999, 0.285]
- [0.808, 0.56, 0.666, -0.999]
- [0.173, -0.384, 0.662, 0.671]
- [-0.202, -0.907, -0.472, 0.305]
- [-0.8276399999999999, -0.687, 0.49, 0.809]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3,
    feedback_gains: evolved, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 8922514844421172322}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 32.180866080251, distance: 49.6363410949707, energy: 5236.80378741249, generation: 48, seed: 8922514844421172322}
