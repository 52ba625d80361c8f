format: creepture-genome/2
segments: 6
weights:
- [0, -1, 1, 1, -1, 0, -1, 0, 1, 0, 0, -1]
- [1, -1, 0, -1, 0, 1, 0, 1, 0, -1, 1, 0]
- [0, -1, 1, -1, 0, -1, 0, 0, 0, -1, 0, -1]
- [1, 1, -1, 0, 1, 0, 0, -1, -1, 1, 0, 1]
- [0, 1, 0, 1, -1, 1, 1, 0, -1, 1, 1, -1]
- [0, 0, -1, -1, 0, 0, 1, 1, 0, 0, 1, -1]
- [0, -1, 0, -1, 0, 0, 0, 0, 1, -1, 1, -1]
- [-1, -1, -1, -1, 0, 0, -1, -1, 0, 0, -1, -1]
- [-1, -1, -1, 1, 1, 0, 0, -1, 1, 1, -1, 1]
- [0, 0, 0, -1, 1, 1, 1, 0, 0, 1, 1, 1]
- [1, 0, -1, 0, -1, 1, 1, 0, -1, -1, 0, 0]
- [0, 1, 0, 1, -1, 1, 1, -1, -1, 0, 1, 0]
initial_state:
- [-0.07979, 0.334, 0.394, -0.827]
- [0.295, 0.431, -0.076, -0.019]
- [0.86, 0.944, -0.936, 0.17126999999999998]
- [-0.772, -0.087, 0.868, 0.711]
- [0.491, -0.22624, -0.295, -0.851]
- [0.66429, 0.289, -0.311, -0.1089]
- [-0.44743, -0.025, -0.286, 0.947]
- [-0.065, -0.79, -0.884, 0.214]
- [-0.895, -0.531, -0.652, 0.3713164]
- [0.966, -0.18, 0.108, -0.428]
- [-0.799, 0.37125, 0.188, -0.61479]
- [0.965, -0.025, -0.452, 0.171]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3954735775278399938}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 185.27664447676204, distance: 203.4917755126953, energy: 16446.84414322339, generation: 148, seed: 3954735775278399938}
