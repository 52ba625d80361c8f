format: creepture-genome/2
segments: 6
weights:
- [0, -1, 1, -1, 0, 0, -1, 0, 1, 1, -1, 0]
- [1, 0, 0, 1, 0, -1, 0, 1, 0, 1, -1, 1]
- [1, -1, -1, -1, 0, 1, 1, -1, -1, 1, 1, -1]
- [-1, 1, -1, -1, 1, 1, 0, 1, 0, 0, 1, 1]
- [-1, -1, 0, 0, 0, -1, -1, -1, 1, 0, -1, 0]
- [1, 1, -1, 0, 1, 0, 0, 0, -1, -1, 1, -1]
- [1, 1, 0, 1, -1, 1, 0, 0, -1, 0, 0, 1]
- [-1, 0, 0, -1, 0, 1, 1, 0, -1, 1, 1, 1]
- [1, -1, -1, 1, -1, 1, 1, 1, 0, -1, -1, -1]
- [1, 0, 1, 0, -1, 0, -1, 0, 0, -1, 1, -1]
- [1, 1, -1, -1, 0, 0, 0, 1, -1, -1, -1, 1]
- [-1, 0, 1, -1, -1, -1, 1, 1, 0, 1, 1, 1]
initial_state:
- [-0.61875, 0.766, 0.023, 0.162]
- [-0.502, -0.711, -0.976, 0.27]
- [0.24846, -0.848, -0.058, 0.13167]
- [0.351, 0.926, 0.305, 0.309]
- [0.101, -0.91, 0.047, -0.618]
- [-0.272, -0.923, 0.834, 0.428]
- [-0.822, -0.564, -0.83556, -0.365]
- [-0.874, 0.998, 0.164, 0.046]
- [0.063, 0.236, -0.148, 0.211]
- [0.967, -0.125, 0.405, 0.69]
- [-0.76923, -0.562, -0.26, 0.026]
- [0.47, -0.539, 0.468, 0.38808000000000004]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3831481070695059561}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 5.310727444355746, distance: 19.286422729492188, energy: 7567.1996905965125, generation: 50, seed: 3831481070695059561}
