format: creepture-genome/2
segments: 5
weights:
- [-1, -1, 0, -1, -1, -1, 1, 0, -1, -1]
- [1, 0, -1, 1, 1, 1, 1, -1, -1, -1]
- [-1, -1, -1, 1, 1, -1, 0, 1, 1, 0]
- [-1, 1, -1, -1, 1, -1, -1, -1, 1, 0]
- [1, 0, -1, 1, 1, 0, 0, -1, 0, 0]
- [1, 0, 0, -1, -1, -1, 0, 0, -1, 0]
- [1, 0, 1, -1, -1, 1, -1, 1, 0, 1]
- [-1, 0, 1, 1, 0, -1, -1, 0, 1, 0]
- [-1, 1, 0, 1, 1, 0, 0, -1, 0, 0]
- [-1, 1, 1, 1, 1, 0, -1, 1, 0, -1]
initial_state:
- [-0.532, 0.207, 0.761, 0.834]
- [-0.357, -0.235, -0.042, 0.9302100000000001]
- [-0.565, 0.469, 0.64, -0.173]
- [0.799, 0.16, 0.044, -0.588]
- [0.664, -0.2772, 0.983, -0.38511]
- [-0.101, -0.988, 0.692, -0.034]
- [-0.065, 0.64647, -0.504, 0.61]
- [0.06, 0.69892, -0.244, 0.55]
- [0.061, 0.392, 0.28, -0.85932]
- [-0.711, -0.274, -0.8345699999999999, -0.70587]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 6682198407787082470}
  body: {engine: box2d, segments: 5, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 192.21400697304546, distance: 234.3509063720703, energy: 14130.260421909365, generation: 103, seed: 6682198407787082470}
