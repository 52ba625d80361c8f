format: creepture-genome/2
segments: 8
weights:
- [1, -1, -1, 1, 0, 0, -1, 0, 0, 0, 1, 1, -1, 0, 0, -1]
- [0, -1, 0, 0, -1, -1, 0, -1, 1, 0, 0, 1, 1, -1, 0, -1]
- [1, -1, 0, -1, 0, -1, 1, 1, -1, 1, -1, 0, 1, 0, -1, 1]
- [-1, -1, 0, 0, 1, 1, -1, 1, 1, -1, 1, -1, 0, -1, 0, 0]
- [-1, 0, -1, 0, 1, 0, -1, -1, 0, -1, 0, 1, 0, 0, 1, -1]
- [-1, 1, -1, 1, -1, 0, 1, 0, -1, -1, 1, 0, 0, -1, -1, -1]
- [-1, 1, 0, 0, -1, -1, -1, 1, -1, -1, -1, -1, 1, 1, -1, -1]
- [0, -1, -1, 0, 1, -1, 0, -1, -1, -1, -1, -1, 0, 1, 1, 1]
- [0, -1, -1, -1, 1, -1, -1, 1, 0, 1, -1, 0, -1, 0, 0, -1]
- [1, -1, 0, 1, 1, 0, 0, 0, -1, 0, 0, 0, -1, 1, 0, -1]
- [1, -1, 1, 1, 1, 1, 0, 0, -1, -1, -1, 0, 0, 0, -1, 0]
- [0, 1, 1, -1, -1, 0, 1, 1, -1, 0, 0, 0, 0, 0, -1, -1]
- [1, -1, -1, -1, -1, -1, 1, 1, 0, 0, -1, 0, -1, 1, 0, 1]
- [1, 1, -1, -1, 0, -1, 1, 0, 0, 1, 1, -1, -1, -1, 1, 0]
- [-1, 1, 0, 1, 1, 0, -1, 1, -1, 0, 1, 0, -1, -1, 0, -1]
- [0, 0, 0, 0, 0, -1, 0, 0, -1, 0, -1, -1, 0, -1, 1, -1]
initial_state:
- [-0.52371, 0.63428, -0.457, 0.373]
- [-0.411, -0.043864299999999995, -0.76861, 0.214]
- [-0.42723, -0.2574, 0.76962, 0.56762]
- [-0.725, -0.29694, 0.903, 0.809]
- [-0.962, -0.324, -0.2881494, 0.492]
- [-0.338, -0.249, -0.805, 0.19503]
- [0.1642361, 0.909, 0.285, 0.186]
- [-0.13917419999999997, 0.971, -0.25245, 0.558]
- [0.086, 0.5, 0.112, 0.429]
- [-0.156, 0.368, -0.679, -0.56]
- [0.529, -0.739, -0.88, 0.707]
- [-0.334, -0.525, 0.218, -0.171]
- [-0.28562800000000005, -0.6, -0.64251, -0.288]
- [0.21879, 0.19998000000000002, -0.077, -0.046]
- [0.249, 0.49, 0.171, 0.79083]
- [-0.967, 0.5368926053699999, -0.347, 0.281]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 5610044911242852474}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 183.8729861726435, distance: 237.52418518066406, energy: 21491.47449428144, generation: 138, seed: 5610044911242852474}
