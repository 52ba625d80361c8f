format: creepture-genome/2
segments: 8
weights:
- [-1, -1, -1, -1, 0, 1, -1, -1, 1, 1, 0, 1, 0, 1, 1, 1]
- [1, 1, -1, -1, -1, 0, 0, 1, -1, -1, 1, 1, 1, 1, 0, 1]
- [0, -1, 1, 0, 0, 1, 0, 1, 0, -1, -1, -1, 1, -1, 0, 0]
- [1, -1, 0, 1, 0, 1, -1, -1, 1, -1, 0, -1, -1, 1, -1, -1]
- [0, 0, 1, -1, 1, 0, 0, 0, -1, 0, -1, -1, 0, 1, 1, 1]
- [1, -1, -1, -1, 1, -1, 1, 1, 0, -1, 1, 0, 1, 1, 0, 1]
- [-1, -1, 1, 1, -1, 1, 0, 0, 0, -1, 0, 0, 0, -1, 0, -1]
- [0, -1, -1, 0, 0, -1, -1, 0, -1, 1, 1, 0, 0, -1, -1, 0]
- [1, 0, 0, -1, 1, 0, 0, 0, 1, 0, 0, 1, -1, 0, 1, -1]
- [0, -1, 0, -1, 0, -1, 0, 0, -1, 0, 0, 1, 0, -1, 0, -1]
- [-1, -1, 1, 0, -1, 0, 1, 0, 1, 1, -1, 0, -1, -1, 0, 1]
- [-1, 0, -1, 0, -1, -1, 1, 1, 1, 1, 0, 1, -1, 1, -1, -1]
- [-1, 0, -1, 0, 0, 1, -1, 1, 0, -1, 0, 0, -1, 0, -1, 1]
- [-1, -1, 1, -1, 0, 1, 1, 1, 1, 0, 1, 1, 0, 1, 1, 0]
- [-1, -1, 1, -1, 1, -1, 1, 1, 0, 1, 1, -1, 1, 1, -1, -1]
- [-1, 1, 0, -1, 0, 0, 0, -1, 0, 1, 1, 0, -1, 1, 1, 1]
initial_state:
- [-0.198, -0.135, -0.8569143, 0.908]
- [-0.06435, -1.0, 0.376, -0.59]
- [0.633, 0.505, -0.72922, 0.10301999999999999]
- [0.878, 0.53833, 0.543, -0.02]
- [-0.694, -0.083, 0.923, 0.172]
- [0.074, 0.858, 0.779, 0.561]
- [0.161, -0.474, -0.53163, 0.32868]
- [0.444, 0.521, -0.072, 0.178]
- [-0.495, 0.039, 0.878, 0.286]
- [0.543, -0.59, -0.131, 0.236]
- [-0.096, -0.468, -0.855, -0.46]
- [0.832, 0.91506, 0.23734999999999998, 0.49005]
- [-0.669, -0.907, 0.169, 0.684]
- [-0.13332, 0.819, 0.188, -0.046]
- [-0.717, 0.669, -0.002, 0.08514]
- [-0.139, -0.287, -0.438, 0.11879999999999999]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 5610044911242852474}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 94.79735146731292, distance: 115.36624145507812, energy: 21661.49492347136, generation: 119, seed: 5610044911242852474}
