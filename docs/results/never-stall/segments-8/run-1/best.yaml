format: creepture-genome/2
segments: 8
weights:
- [0, -1, 0, 0, 1, 1, 0, -1, -1, 1, 1, -1, 1, -1, 1, 0]
- [0, -1, 1, -1, -1, -1, 1, -1, -1, 0, -1, 0, 1, -1, -1, 1]
- [0, -1, 1, 1, 1, 0, 0, 1, 1, -1, -1, 1, -1, 0, -1, -1]
- [0, 0, 0, -1, 0, 0, 1, -1, -1, 1, 0, -1, -1, -1, 1, 1]
- [0, 0, -1, 0, 1, 1, 1, 0, -1, 1, 1, 1, -1, 1, 1, 0]
- [1, 0, -1, 1, 0, 0, 0, -1, 1, 0, 0, -1, -1, 1, 1, 1]
- [-1, -1, -1, 1, -1, 1, 1, -1, 1, -1, 1, 0, 1, 1, -1, 1]
- [0, -1, -1, 1, -1, -1, 1, 1, -1, 0, 0, 1, 1, -1, -1, -1]
- [0, -1, 0, 1, 1, -1, 1, 1, 1, -1, 1, -1, 1, -1, 1, -1]
- [1, -1, 1, 0, 0, 1, 1, 1, 1, -1, 1, 1, -1, -1, 0, 1]
- [-1, 0, 0, 1, -1, 1, 1, -1, -1, -1, -1, 1, -1, 0, 1, -1]
- [1, -1, 0, 0, 1, 0, 0, 1, 0, -1, -1, -1, -1, 1, -1, 0]
- [-1, 0, -1, 1, 1, 1, 1, 1, 1, 0, 0, 1, 0, 1, 1, 0]
- [0, 1, 0, 1, -1, 1, 0, 1, 1, 0, 0, -1, 1, 1, 1, -1]
- [-1, 1, 0, 0, 1, -1, 0, 1, 1, 0, 1, -1, -1, 1, 1, 0]
- [-1, -1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0, -1, 1, 0, -1]
initial_state:
- [-0.716, -0.859, -0.664, -0.516]
- [0.077, 0.459, -0.45837, 0.457]
- [-0.312, -0.478, 0.237, -0.289]
- [-0.424, -0.501, 0.079, -0.316]
- [0.048, 0.005, 0.373, 0.673]
- [0.582, 0.085, 0.315, -0.278]
- [-0.754, -0.952, 0.775, 0.072]
- [0.737, -0.725, 0.281, -0.3]
- [-0.125, -0.664, 0.866, -0.899]
- [0.748, -0.086, 0.335, -0.123]
- [0.799, 0.9867699999999999, 0.968, 0.168]
- [0.05, 0.073, -0.10504, 0.76]
- [0.051, -0.78, -0.398, -0.598]
- [-0.479, 0.635, -0.467, 0.989]
- [-0.131, -0.188, -0.621, 0.798]
- [0.285, -0.154, -0.471, -0.449]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 4568533196201087347}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 3.3864887250654103, distance: 31.814285278320312, energy: 20995.28016733635, generation: 21, seed: 4568533196201087347}
