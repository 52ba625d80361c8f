format: creepture-genome/2
segments: 6
weights:
- [1, 0, -1, 1, 1, 0, 0, -1, -1, 0, -1, 0]
- [-1, 1, 0, 1, -1, 0, 1, -1, 1, 1, 1, 0]
- [-1, 0, 0, 1, -1, 0, -1, 1, 0, 1, 1, 1]
- [-1, -1, 0, -1, 0, 0, -1, -1, -1, -1, 0, -1]
- [0, 0, 0, 0, 1, 0, 0, 1, 0, -1, 0, -1]
- [-1, 0, -1, -1, 1, -1, -1, -1, 1, -1, -1, 1]
- [-1, 1, -1, 1, 1, 1, 0, 0, 0, 1, 1, -1]
- [0, -1, 1, 1, -1, 0, 1, 1, 0, 1, -1, 1]
- [0, 1, 1, 0, 0, 0, 1, -1, 1, 0, -1, 1]
- [1, 1, 1, 1, 0, -1, -1, 0, 0, 1, 1, -1]
- [0, -1, 1, 1, -1, -1, 1, 0, 0, -1, 1, 1]
- [1, 0, 1, -1, 0, 0, -1, -1, -1, 1, 0, -1]
initial_state:
- [-0.28, -0.556, -0.24, 0.85338]
- [-0.963, 0.898, -0.631, 0.552]
- [0.619, -0.88308, 0.462, 0.86]
- [-0.741, 0.301, -0.8120400000000001, -0.16]
- [0.816, 0.384, 0.72, 0.249]
- [-0.877, -0.652, -0.841, -0.158]
- [0.488, -0.46, 0.477, -0.622]
- [0.454, -0.988, 0.743, 0.234]
- [-0.9018900000000001, 0.83, -0.729, 0.265]
- [0.36530999999999997, -0.667, -0.47, -0.55]
- [0.299, -0.159, -0.16362000000000002, -0.064]
- [-0.45854, 0.746, -0.645, -0.015]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 594432078967048507}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: slope, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 16.386292023005602, distance: 42.614768981933594, energy: 8048.143450385059, generation: 49, seed: 594432078967048507}
