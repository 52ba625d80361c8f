format: creepture-genome/2
segments: 6
weights:
- [0, 0, 0, 0, 1, -1, 1, 0, 1, 0, 1, 1]
- [0, -1, 0, 0, -1, -1, -1, 1, -1, -1, 1, 0]
- [0, 0, -1, 0, 1, -1, 1, -1, -1, 0, -1, 0]
- [1, -1, 0, 1, -1, -1, 0, 0, 0, 1, -1, 0]
- [-1, 1, 1, 1, 0, 1, 1, 0, 1, 0, 0, 1]
- [0, 1, 0, 0, -1, 0, 1, 1, -1, -1, 1, -1]
- [-1, 1, 0, 1, -1, 0, -1, -1, -1, -1, -1, 1]
- [0, 0, -1, 1, 0, -1, 1, 0, 0, 0, 0, -1]
- [0, -1, -1, 0, 1, -1, -1, -1, 0, 1, 0, -1]
- [-1, 1, 0, 0, 1, 0, 0, -1, -1, 0, 1, -1]
- [1, 1, 0, -1, 0, 0, -1, 0, 0, 0, 1, 0]
- [-1, -1, 1, 1, 1, 1, -1, -1, -1, -1, 1, 0]
initial_state:
- [-0.801, -0.926, -0.201, -0.035]
- [-0.576, 0.25, -0.894, 0.574]
- [0.246, -0.41480999999999996, -0.979, 0.85749]
- [0.84645, -0.053, 0.18281, -0.57]
- [0.083, 0.799, -0.48075999999999997, -0.42]
- [0.891, -0.211, 0.343, -0.507]
- [-0.143, -0.05, -0.60588, 0.5312600000000001]
- [0.251, -0.009, -0.985, 0.53732]
- [-0.493, 0.244, -0.569, 0.449]
- [-0.599, 0.85833, 0.229, 0.171]
- [0.621, 0.133, 0.22176, -0.522]
- [-0.982, 0.509, 0.492, 0.481]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3954735775278399938}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 43.2331869498325, distance: 54.02373504638672, energy: 7930.366319141021, generation: 53, seed: 3954735775278399938}
