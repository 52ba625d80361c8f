format: creepture-genome/2
segments: 6
weights:
- [0, -1, -1, 0, -1, 1, 1, -1, 0, 1, 0, -1]
- [1, 1, 0, 1, 1, -1, -1, 0, 1, -1, 1, 1]
- [1, -1, 0, 1, -1, 0, -1, 1, -1, -1, 1, -1]
- [-1, 1, 1, 0, -1, -1, 0, -1, 1, 1, -1, -1]
- [-1, -1, -1, 1, 1, 0, 1, -1, 0, 1, -1, 0]
- [0, -1, -1, 0, 1, 1, -1, 1, -1, 0, 1, 1]
- [1, 0, 1, 1, 0, -1, 1, 1, -1, 0, 1, -1]
- [0, 0, 0, 0, 1, 1, 0, 1, 1, 0, -1, -1]
- [1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, -1]
- [1, 0, -1, 0, -1, 0, -1, -1, 1, 1, -1, 1]
- [-1, 1, -1, 0, -1, 1, -1, -1, -1, -1, 0, 0]
- [-1, -1, 0, 0, 1, 0, 0, -1, 1, 1, 1, 1]
initial_state:
- [0.931, 0.844, -0.447, 0.839]
- [-0.879, -0.502, 0.895, 0.631]
- [-0.769, -0.591, 0.82, -0.408]
- [0.174, -0.496, -0.946, 0.775]
- [0.137, 0.339, -0.757, 0.115]
- [-0.927, -0.461, 0.348, 0.593]
- [-0.562, -0.451, -0.163, -0.66]
- [-0.8919900000000001, 0.062, 0.817, 0.784]
- [0.831, 0.83, 0.194, 0.078]
- [-0.722, -0.149, -0.892, -0.5555]
- [0.465, -0.575, -0.221, -0.802]
- [0.927, 0.24846, 0.387, 0.345]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 594432078967048507}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 12.562264288183002, distance: 22.596900939941406, energy: 6968.695362409399, generation: 24, seed: 594432078967048507}
