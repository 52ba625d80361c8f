format: creepture-genome/2
segments: 8
weights:
- [1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, -1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, -1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, -1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, -1, 1, -1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, -1, 1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, -1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, -1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1]
initial_state:
- [0.198, 0.175, -0.356, -0.889]
- [0.247, 0.193, -0.12, -0.808]
- [0.10014285714285717, 0.15742857142857142, -0.3251428571428572, -0.6890000000000002]
- [0.19342857142857142, 0.20900000000000002, -0.006428571428571422, -0.7290000000000001]
- [0.0022857142857143076, 0.13985714285714285, -0.29428571428571426, -0.489]
- [0.13985714285714287, 0.225, 0.10714285714285715, -0.65]
- [-0.09557142857142854, 0.12228571428571428, -0.2634285714285714, -0.28900000000000003]
- [0.08628571428571427, 0.241, 0.22071428571428575, -0.5710000000000001]
- [-0.1934285714285714, 0.1047142857142857, -0.2325714285714286, -0.08900000000000008]
- [0.032714285714285724, 0.257, 0.3342857142857143, -0.492]
- [-0.2912857142857143, 0.08714285714285713, -0.2017142857142857, 0.11099999999999999]
- [-0.020857142857142866, 0.273, 0.44785714285714295, -0.41300000000000003]
- [-0.38914285714285707, 0.06957142857142858, -0.17085714285714287, 0.31099999999999994]
- [-0.07442857142857141, 0.289, 0.5614285714285715, -0.334]
- [-0.487, 0.052, -0.14, 0.511]
- [-0.128, 0.305, 0.675, -0.255]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 48, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 1}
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
