format: creepture-genome/2
segments: 6
weights:
- [-1, 0, 0, -1, 0, -1, -1, 1, 1, 1, -1, 1]
- [-1, 0, 1, 0, -1, 1, -1, -1, -1, -1, 1, 0]
- [1, 1, -1, -1, -1, 1, 1, 1, 0, -1, -1, 0]
- [1, -1, 0, 0, 1, -1, 1, -1, 0, -1, 1, -1]
- [-1, -1, -1, -1, 0, 1, 1, 0, -1, -1, 1, 1]
- [0, 0, 0, 1, -1, 0, -1, 1, 0, 0, 1, -1]
- [1, -1, 0, 0, -1, 0, 0, 1, -1, 0, -1, 0]
- [-1, -1, -1, -1, 0, 0, 0, 1, 1, 0, 1, 0]
- [0, 0, -1, 1, 1, -1, 0, 1, -1, 1, 1, 1]
- [1, 1, -1, 1, 1, 1, 0, 0, -1, -1, 1, -1]
- [1, 0, -1, 1, -1, 1, 1, 0, -1, -1, -1, -1]
- [-1, 0, 1, 1, -1, 1, 1, 0, -1, 1, 1, 1]
initial_state:
- [-0.429, -0.0629937, -0.815, -0.285]
- [0.642, -0.621, 0.732, 0.05353]
- [0.843, -0.17, 0.109, 0.382]
- [0.193, -0.337, 0.36333, 0.309]
- [-0.61, -0.04242, -0.262, 0.574]
- [-0.34, -0.923, 0.6958899999999999, 0.033]
- [0.257, -0.836, -0.787, -0.374]
- [0.63226, 0.198, -0.091, -0.705]
- [-0.804, 0.392, 0.536, 0.899]
- [0.514, -0.812, -0.34154999999999996, 0.657]
- [0.023, -0.627, -0.848, 0.214]
- [0.251, -0.809, 0.88, 0.101]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3831481070695059561}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: slope, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 46.161810310576755, distance: 54.895347595214844, energy: 8243.533566372233, generation: 56, seed: 3831481070695059561}
