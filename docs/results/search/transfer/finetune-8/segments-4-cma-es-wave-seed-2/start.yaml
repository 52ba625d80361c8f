format: creepture-genome/2
segments: 8
weights:
- [0, 0, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [-1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [-1, 0, -1, -1, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [-1, 1, -1, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, -1, 0, -1, -1, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, -1, 1, -1, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, -1, 0, -1, -1, -1, 1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, -1, 1, -1, -1, 1, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, -1, 0, -1, -1, -1, 1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, -1, 1, -1, -1, 1, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, -1, 0, -1, -1, -1, 1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, -1, 1, -1, -1, 1, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, -1, -1, -1, 1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, -1, -1, 1, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, -1, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, -1, -1]
initial_state:
- [-0.965, 0.926, 0.398, -0.708]
- [-0.898, -0.649, 0.761, -0.396]
- [-0.7991428571428572, 0.7241428571428572, 0.45628571428571435, -0.5708571428571428]
- [-0.91, -0.6401428571428572, 0.7260000000000001, -0.3728571428571429]
- [-0.6332857142857142, 0.5222857142857144, 0.5145714285714286, -0.43371428571428566]
- [-0.9219999999999999, -0.6312857142857142, 0.6910000000000001, -0.3497142857142857]
- [-0.46742857142857136, 0.32042857142857145, 0.5728571428571428, -0.29657142857142854]
- [-0.9339999999999999, -0.6224285714285713, 0.6559999999999999, -0.32657142857142857]
- [-0.3015714285714286, 0.11857142857142866, 0.6311428571428572, -0.15942857142857145]
- [-0.946, -0.6135714285714287, 0.621, -0.30342857142857144]
- [-0.13571428571428568, -0.0832857142857143, 0.6894285714285715, -0.02228571428571427]
- [-0.958, -0.6047142857142856, 0.5860000000000001, -0.2802857142857143]
- [0.03014285714285711, -0.28514285714285703, 0.7477142857142857, 0.11485714285714282]
- [-0.97, -0.5958571428571429, 0.551, -0.2571428571428572]
- [0.196, -0.487, 0.806, 0.252]
- [-0.982, -0.587, 0.516, -0.234]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 48, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 2}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0}
  search: {algorithm: cma-es, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, sigma: 0.1, cma_population: 0}
  genome: {encoding: direct}
result: {}
