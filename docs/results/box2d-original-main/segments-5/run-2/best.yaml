format: creepture-genome/2
segments: 5
weights:
- [-1, 0, 1, 0, 0, 0, 1, 1, 0, -1]
- [1, 0, 0, 0, 0, 0, -1, -1, 1, 1]
- [1, 0, -1, 1, -1, 1, 0, 0, -1, 1]
- [-1, 1, 0, -1, 0, 0, -1, 1, 0, -1]
- [0, -1, 0, 1, -1, 0, -1, 0, 0, -1]
- [1, -1, 0, 1, 0, -1, 0, -1, -1, 1]
- [1, 1, 0, 0, 0, -1, -1, 1, -1, 1]
- [-1, 1, -1, -1, -1, -1, 1, -1, 0, 0]
- [-1, 0, 1, 1, 0, 0, 0, 0, 1, 0]
- [0, 1, 1, 1, 1, 0, 1, 1, 0, -1]
initial_state:
- [0.065, -0.302, -0.324, -0.915]
- [-0.429, -0.838, -0.481, -0.328]
- [-0.565, 0.281, -0.673, -0.40491]
- [0.229, 0.84638, -0.006, 0.098]
- [0.217, -0.523, -0.485, 0.247]
- [-0.263, -0.176, -0.497, -0.889]
- [-0.175, 0.454, 0.051, -0.91]
- [-0.81, 0.331, -0.511, 0.7]
- [-0.579, 0.178, -0.3309669, 0.505]
- [0.397, -0.582, 0.189, 0.959]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 70, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 6682198407787082470}
  body: {engine: box2d, segments: 5, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 31.666666666666668, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0,
    scale: 1.0, measure: eq6, plugin: ''}
result: {fitness: 33.040823415974735, distance: 36.712379455566406, energy: 3671.556039591668, generation: 135, seed: 6682198407787082470}
