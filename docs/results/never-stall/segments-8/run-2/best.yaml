format: creepture-genome/2
segments: 8
weights:
- [0, 0, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 0, -1, -1, 1]
- [0, 0, 0, 1, 0, 0, -1, -1, 1, 0, 0, 0, -1, -1, -1, 1]
- [0, -1, 0, 1, -1, 1, -1, -1, 0, 1, 0, -1, -1, -1, 1, 0]
- [0, 0, 1, -1, -1, 0, -1, -1, -1, -1, 0, 0, -1, -1, 1, -1]
- [-1, 0, -1, -1, 1, -1, 0, 0, -1, 1, 0, 1, 1, -1, -1, 1]
- [0, 1, -1, -1, 1, -1, -1, -1, -1, -1, 1, 0, 0, -1, 1, -1]
- [-1, 1, -1, 1, -1, -1, 0, 1, 1, 1, -1, -1, 1, -1, -1, 1]
- [1, 1, 0, 1, 1, 0, 0, 1, 1, -1, -1, -1, 1, 1, 1, -1]
- [1, 0, -1, 0, -1, 1, -1, 0, -1, 1, 0, -1, -1, 1, 0, 1]
- [0, 1, 1, -1, 1, 1, -1, -1, -1, 0, 1, 0, -1, 0, 0, 0]
- [1, -1, 0, -1, 1, -1, 0, -1, 0, 0, 1, 0, 1, -1, 0, -1]
- [-1, 1, 0, -1, 1, 0, -1, 1, -1, 1, 0, 0, 1, -1, -1, 0]
- [0, -1, 0, 1, -1, -1, 1, 1, 1, 1, 0, 0, 1, 1, 0, 0]
- [0, -1, 0, -1, 0, 0, 0, 0, 1, 1, -1, -1, -1, -1, 0, -1]
- [-1, 0, -1, -1, 1, 1, -1, 0, 0, -1, 1, -1, 0, -1, 0, -1]
- [0, 0, 0, 1, -1, 0, -1, 0, 1, 0, 0, 0, -1, 0, -1, -1]
initial_state:
- [-0.366, 0.25047, 0.21816, -0.832]
- [0.85, -0.5484600000000001, -0.231, -0.606]
- [0.672, 0.127, -0.187, 0.467]
- [0.699, 0.108, 0.997, -0.90496]
- [-0.322, -0.544, -0.929, -0.213]
- [0.6920099999999999, -0.485, -0.858, 0.252]
- [0.4848, 0.45854, 0.633, -0.44137]
- [0.158, 0.618, -0.116, -0.65549]
- [0.61812, 0.52, 0.8211299999999999, -0.494]
- [-0.93, -0.101, 0.31086, -0.818]
- [-0.39303000000000005, -0.704, 0.65, -0.19701000000000002]
- [0.017, -0.6544800000000001, -0.725, -0.096]
- [0.443, 0.699, 0.352, 0.527]
- [0.535, -0.354, 0.978, 0.99]
- [-0.537, -0.14745999999999998, -0.6336, 0.93]
- [0.387, 0.491, -0.75952, -0.856]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3709673357700601710}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 185.62268135119646, distance: 241.4081268310547, energy: 21745.8156042992, generation: 142, seed: 3709673357700601710}
