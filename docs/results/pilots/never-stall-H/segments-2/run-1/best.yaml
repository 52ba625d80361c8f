format: creepture-genome/2
segments: 2
weights:
- [1, 0, 0, 1]
- [0, -1, 1, 1]
- [-1, 1, 1, -1]
- [0, 1, 0, -1]
initial_state:
- [0.439, -0.751, -0.657, -0.915]
- [0.21917, -0.05, 0.826, -0.91607]
- [-0.63, 0.323, -0.522, 0.824]
- [-0.081608, 0.82, 0.553, -0.482]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 290143582464564963}
  body: {engine: box2d, segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 6, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 106.8462367929819, distance: 134.4789171218872, energy: 2822.4001127388046, generation: 110, seed: 290143582464564963}
