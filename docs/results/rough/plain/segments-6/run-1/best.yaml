format: creepture-genome/2
segments: 6
weights:
- [0, 0, 0, 0, 0, -1, 1, 1, 1, 0, 0, -1]
- [1, -1, -1, -1, 0, 1, 0, 1, 0, 1, 0, -1]
- [1, 0, 0, 0, -1, 1, 1, 0, 0, -1, 1, 0]
- [-1, 1, -1, 1, 0, 0, 1, 0, 1, -1, -1, 0]
- [-1, 0, -1, -1, -1, 1, 1, -1, 0, 1, 1, -1]
- [1, 1, 1, -1, 1, -1, -1, 0, 0, 1, 1, -1]
- [0, 1, 1, -1, -1, -1, -1, 1, 0, -1, 0, 0]
- [0, 0, 0, 1, -1, -1, 0, 1, 1, 1, 0, -1]
- [1, 1, 0, -1, 1, -1, -1, 1, -1, 0, -1, 1]
- [0, 0, 1, -1, 1, 1, 0, 1, 1, -1, 1, 0]
- [0, 1, -1, 1, 0, 0, 1, 0, -1, -1, -1, 0]
- [0, 1, 0, -1, 1, 1, 0, 0, -1, 0, 0, 1]
initial_state:
- [-0.429, 0.504, -0.46864, 0.162]
- [-0.759, -0.621, 0.729, 0.515]
- [0.221, -0.716, 0.109, -0.276]
- [-0.8584999999999999, -0.122, 0.966, 0.309]
- [-0.712, -0.9009, 0.299, 0.286]
- [-0.89001, -0.299, 0.961, 0.317]
- [-0.036, 0.66627, -0.017, -0.03]
- [0.939, 0.198, 0.848, 0.303]
- [-0.29, 0.35, 0.536, 0.898]
- [0.559, -0.814, -0.985, 0.824]
- [0.321, 0.907, 0.535, 0.252]
- [-0.257, -0.421, -0.897, 0.55045]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3831481070695059561}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 52.759290797422544, distance: 65.96623992919922, energy: 8064.490468132155, generation: 59, seed: 3831481070695059561}
