format: creepture-genome/2
segments: 4
weights:
- [0, -1, -1, -1, 1, 0, 1, -1]
- [-1, 1, -1, 1, 0, 1, -1, -1]
- [1, 0, -1, 1, 1, -1, 0, 1]
- [0, 0, -1, -1, 1, -1, 0, 0]
- [0, 0, -1, 1, -1, 1, -1, 1]
- [-1, 1, -1, 1, -1, 1, 1, 1]
- [-1, 1, 1, 0, -1, -1, 1, 0]
- [-1, -1, -1, -1, 0, 1, 1, -1]
initial_state:
- [-0.675, -0.563, -0.8362799999999999, 0.959]
- [-0.556, -0.948, -0.48, -0.252]
- [0.501, 0.555, 0.615, -0.975]
- [-0.027, 0.626, -0.594, -0.625]
- [0.463, 0.597, -0.167, 0.89298]
- [-0.712, -0.331, -0.953, -0.769]
- [0.872, 0.89991, -0.868, 0.495]
- [0.156, 0.389, -0.608, 0.707]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 70, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 1118103096167917567}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 31.666666666666668, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0,
    scale: 1.0, measure: eq6, plugin: ''}
result: {fitness: 71.29022814996713, distance: 74.90424728393555, energy: 2891.215307174733, generation: 130, seed: 1118103096167917567}
