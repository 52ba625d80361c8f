format: creepture-genome/2
segments: 8
weights:
- [0, 0, 0, -1, 0, 1, 0, -1, 1, 0, 0, 0, 1, 1, 0, 0]
- [-1, 0, 1, -1, 1, 0, 0, -1, -1, 0, 1, 1, 1, 0, 1, 1]
- [0, -1, -1, 0, 1, -1, 0, -1, 0, -1, -1, 1, 0, 0, -1, 0]
- [0, 0, -1, 0, 0, 1, 1, -1, -1, 1, 0, -1, 1, 1, -1, 1]
- [-1, 1, -1, -1, -1, 1, 0, 1, 1, 1, -1, 0, -1, 0, 1, 0]
- [1, 0, 1, 1, 0, 1, 0, 1, -1, -1, 1, -1, -1, 0, 0, -1]
- [-1, 0, -1, 1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 0]
- [1, 0, 1, 1, 0, -1, 0, 1, 0, -1, -1, -1, -1, -1, -1, -1]
- [0, -1, 0, 0, 1, 0, 0, 1, 0, 1, 0, 1, -1, -1, 1, -1]
- [1, 1, -1, 0, 1, 1, 1, 1, 1, -1, 1, 1, -1, -1, 1, 1]
- [1, 0, 0, -1, 0, -1, 0, 1, -1, -1, -1, 0, -1, 0, -1, -1]
- [1, -1, 1, 1, -1, 1, -1, 1, 0, -1, -1, -1, 0, 1, -1, 0]
- [0, 0, 1, 0, 1, -1, 1, -1, 1, 0, -1, 1, -1, 1, 1, 1]
- [1, 1, -1, 0, -1, 1, 0, 0, 1, 1, 0, -1, 0, -1, 1, 0]
- [-1, 1, 0, 1, -1, 1, 0, 0, 1, 0, 1, 1, -1, 1, 0, -1]
- [-1, 0, 0, 1, 0, 0, -1, 0, 1, 1, -1, 0, -1, 1, 0, 1]
initial_state:
- [-0.716, 0.518, -0.664, 0.467]
- [0.077, -0.13, 0.546, -0.243]
- [-0.312, -0.478, -0.199, -0.289]
- [-0.801, -0.563, -0.765, -0.316]
- [0.753, 0.585, -0.06, 0.774]
- [0.574, 0.1515, 0.548, -0.278]
- [-0.87163, -0.9615199999999999, 0.516, -0.379]
- [0.22018, -0.725, -0.162, 0.36158]
- [0.971, 0.617, 0.036, -0.837]
- [0.748, -0.086, 0.0, -0.411]
- [-0.502, -0.475, 0.308, -0.667]
- [-0.173, -0.359, -0.104, 0.65246]
- [-0.065, -0.943, -0.398, -0.60398]
- [-0.004, 0.635, -0.129, 0.989]
- [-0.45854, -0.188, -0.854, -0.793]
- [0.747, 0.121, -0.471, -0.299]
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
result: {fitness: 92.10847844741349, distance: 127.02923583984375, energy: 21625.260715663975, generation: 144, seed: 4568533196201087347}
