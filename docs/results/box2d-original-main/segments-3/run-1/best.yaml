format: creepture-genome/2
segments: 3
weights:
- [-1, 0, 0, 0, 1, -1]
- [-1, 1, 1, 0, -1, -1]
- [0, 1, 1, 1, 0, 1]
- [1, -1, 1, -1, 1, 0]
- [0, -1, 1, -1, -1, 0]
- [1, -1, 1, 0, 1, 0]
initial_state:
- [0.479, 0.635, 0.765, -0.456]
- [-0.128, -0.272, 0.6817500000000001, 0.62]
- [-0.469, -0.644, -0.98, 0.61083]
- [-0.002, -0.66, -0.36729, 0.22374]
- [0.779, -0.551, 0.356, -0.025]
- [0.851, -0.846, -0.26, 0.30789]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 70, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3256900100695934074}
  body: {engine: box2d, segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 31.666666666666668, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0,
    scale: 1.0, measure: eq6, plugin: ''}
result: {fitness: 74.6239765536804, distance: 78.39581489562988, energy: 2263.10300516969, generation: 147, seed: 3256900100695934074}
