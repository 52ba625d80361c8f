format: creepture-genome/2
segments: 6
weights:
- [1, -1, 0, -1, 1, -1, -1, 1, -1, -1, 0, 1]
- [0, 0, 0, 1, -1, -1, -1, 0, 0, 0, -1, -1]
- [-1, 1, 0, -1, 1, 1, 0, -1, -1, 0, 0, 1]
- [0, -1, -1, 0, 0, 0, 0, 0, 1, 1, 1, -1]
- [-1, 0, -1, -1, 1, -1, 0, 1, -1, 0, 1, 0]
- [1, 0, 1, 0, -1, -1, 1, -1, 0, 1, -1, -1]
- [-1, 1, 1, 1, 1, 1, 1, -1, 0, -1, 1, -1]
- [0, 0, 0, -1, 0, 1, -1, -1, 1, -1, 1, 0]
- [-1, 0, 0, 1, -1, -1, 1, -1, 0, 1, 0, 1]
- [-1, 0, 1, -1, -1, 0, 0, -1, -1, 0, 1, 1]
- [-1, -1, -1, 1, 0, 1, 0, -1, 0, -1, -1, 1]
- [1, 0, -1, 0, -1, -1, -1, 1, -1, 1, 1, -1]
initial_state:
- [-0.034, 0.753, -0.312, -0.705]
- [-0.9438363, -0.19, -0.238, 0.959]
- [-0.43758, -0.425, 0.88, 0.882]
- [-0.292, -0.383, -0.035350000000000006, 0.517]
- [-0.96051, 0.785, 0.736, 0.74]
- [-0.57, 0.781, -0.129, -0.714]
- [0.411, 0.092, 0.327, -0.688]
- [0.928, 0.176, 0.37521, -0.473]
- [0.672, 0.36, -0.084, 0.639]
- [0.928, -0.713, -0.47, 0.174]
- [0.299, 0.756, -0.365, -0.377]
- [-0.41713, -0.418, 0.825, 0.292]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 594432078967048507}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 33.515604115004024, distance: 46.57672119140625, energy: 7934.724104348613, generation: 50, seed: 594432078967048507}
