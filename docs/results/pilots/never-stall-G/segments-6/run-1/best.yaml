format: creepture-genome/2
segments: 6
weights:
- [1, 0, 0, 0, 0, 0, 1, 0, 1, 1, -1, 1]
- [-1, -1, 1, -1, 0, -1, 1, 1, 0, -1, 0, -1]
- [1, -1, -1, 0, -1, 0, 1, -1, -1, -1, -1, 0]
- [-1, -1, -1, 1, 1, 0, 0, 1, -1, -1, 0, 1]
- [-1, 0, 1, 0, -1, -1, -1, -1, -1, 1, -1, 1]
- [-1, -1, 1, -1, 0, -1, 1, 1, -1, 1, 1, -1]
- [1, 0, -1, 0, 0, 1, 1, 0, 0, -1, 0, -1]
- [-1, 0, -1, 0, 1, -1, 0, 1, 0, -1, -1, -1]
- [-1, -1, 0, 1, 1, 0, -1, -1, -1, 0, -1, 1]
- [-1, 1, 0, 0, -1, 1, 1, -1, 1, -1, 1, 0]
- [0, 1, 0, 1, -1, 1, 1, -1, -1, -1, -1, -1]
- [-1, 0, 1, 0, -1, 0, 0, 0, 0, 1, 1, 1]
initial_state:
- [0.671, -0.131, -0.464, 0.003]
- [-0.759, -0.621, -0.41308999999999996, 0.27]
- [0.29, -0.17, -0.216, 0.63428]
- [0.873, -0.86625, 0.367, -0.588]
- [0.13231, -0.162, -0.834, -0.354]
- [-0.388, -0.299, 0.483, 0.132]
- [-0.234, -0.573, -0.923, 0.165]
- [-0.765, -0.31007, -0.6649335000000001, 0.221]
- [0.505, -0.611, -0.44, -0.48708]
- [0.868, -0.058, -0.262, -0.574]
- [-0.679, -0.201, 0.17776, -0.358]
- [-0.917, 0.24947, 0.043, -0.82]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3831481070695059561}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 181.32428581793346, distance: 201.7111053466797, energy: 16284.375524490566, generation: 111, seed: 3831481070695059561}
