format: creepture-genome/2
segments: 4
weights:
- [-1, 1, -1, 0, 0, 0, 0, 1]
- [-1, -1, 0, -1, -1, -1, 1, 0]
- [1, -1, -1, 0, -1, -1, 0, -1]
- [1, 0, -1, -1, 1, 1, -1, -1]
- [1, 1, 0, 1, -1, 1, 1, 1]
- [0, 1, -1, -1, -1, -1, 1, 1]
- [-1, 1, 0, -1, 0, -1, -1, -1]
- [-1, 1, 1, -1, 0, 1, 1, 0]
initial_state:
- [-0.103, -0.128, 0.572, 0.72]
- [-0.807, -0.591, 0.215, -0.445]
- [0.278, 0.604, -0.40886999999999996, 0.98604]
- [0.159, 0.018, -0.069, -0.595]
- [-0.63756, 0.178, 0.639, 0.07821]
- [0.29, 0.21109, 0.726, 0.27]
- [-0.077, -0.792, -0.62, 0.13]
- [-0.43263, -0.909, 0.742, 0.309]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 7160645893321386302}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 110.07179551344382, distance: 122.74240493774414, energy: 5700.9376287506, generation: 42, seed: 7160645893321386302}
