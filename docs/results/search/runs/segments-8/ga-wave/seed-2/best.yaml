format: creepture-genome/2
segments: 8
weights:
- [0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [-1, 0, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [-1, 0, 1, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, -1, 0, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, -1, 0, 1, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, -1, 0, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, -1, 0, 1, 1, 0, 1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, -1, 0, 1, -1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, -1, 0, 1, 1, 0, 1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 1, -1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 1, 1, 0, 1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 1, -1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 1, 1, 0, 1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 1, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 1, 1]
initial_state:
- [0.992, -0.629, -0.211, 0.362]
- [-0.416, -0.275, -0.496, 0.476]
- [0.7258285714285715, -0.3988457142857143, -0.09257142857142857, 0.37957142857142856]
- [-0.36000000000000004, -0.2845714285714286, -0.3762857142857143, 0.4602857142857143]
- [0.45965714285714293, -0.1686914285714286, 0.025857142857142856, 0.39714285714285713]
- [-0.304, -0.29414285714285715, -0.2565714285714286, 0.4445714285714285]
- [0.19348571428571432, 0.0614628571428571, 0.1442857142857143, 0.4147142857142857]
- [-0.24799999999999997, -0.3037142857142857, -0.13685714285714284, 0.4288571428571428]
- [-0.07268571428571424, 0.2916171428571428, 0.26271428571428573, 0.4322857142857143]
- [-0.192, -0.3132857142857143, -0.017142857142857154, 0.41314285714285715]
- [-0.3388571428571429, 0.5217714285714286, 0.38114285714285717, 0.44985714285714284]
- [-0.13599999999999998, -0.32285714285714284, 0.10257142857142859, 0.39742857142857146]
- [-0.6050285714285712, 0.7519257142857142, 0.49957142857142856, 0.4674285714285714]
- [-0.08000000000000002, -0.33242857142857146, 0.22228571428571425, 0.3817142857142857]
- [-0.8712, 0.98208, 0.618, 0.485]
- [-0.024, -0.342, 0.342, 0.366]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 2}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0}
  search: {algorithm: ga, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, sigma: 0.3, cma_population: 0}
  genome: {encoding: wave}
result: {fitness: 1.1895596615687887, distance: 3.3359222412109375, energy: 3434.180127427438, generation: 34, seed: 2, stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
