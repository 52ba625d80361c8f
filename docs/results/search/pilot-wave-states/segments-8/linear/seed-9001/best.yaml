format: creepture-genome/2
segments: 8
weights:
- [0, 1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, -1, 1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1]
initial_state:
- [0.956, -0.572, -0.781, 0.729]
- [0.544, -0.65, -0.909, -0.553]
- [0.9195714285714286, -0.3571428571428571, -0.5504285714285715, 0.6741428571428572]
- [0.33528571428571435, -0.6924285714285714, -0.9184285714285715, -0.4546657142857144]
- [0.8831428571428571, -0.14228571428571424, -0.31985714285714295, 0.6192857142857142]
- [0.1265714285714286, -0.7348571428571429, -0.9278571428571429, -0.3563314285714286]
- [0.8467142857142856, 0.07257142857142862, -0.0892857142857143, 0.5644285714285714]
- [-0.08214285714285713, -0.7772857142857142, -0.9372857142857143, -0.25799714285714287]
- [0.8102857142857143, 0.2874285714285715, 0.14128571428571424, 0.5095714285714286]
- [-0.2908571428571428, -0.8197142857142856, -0.9467142857142856, -0.15966285714285716]
- [0.7738571428571428, 0.5022857142857144, 0.37185714285714283, 0.4547142857142857]
- [-0.49957142857142856, -0.8621428571428571, -0.9561428571428572, -0.06132857142857141]
- [0.7374285714285713, 0.7171428571428571, 0.6024285714285713, 0.3998571428571428]
- [-0.7082857142857143, -0.9045714285714285, -0.9655714285714285, 0.03700571428571427]
- [0.701, 0.932, 0.833, 0.345]
- [-0.917, -0.947, -0.975, 0.13534000000000002]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 30, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 9001}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0}
  search: {algorithm: ga, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, emitters: 5, patience: 1, learning_rate: 0.1, sigma: 0.3, cma_population: 0,
    restart: none}
  genome: {encoding: wave, wave_states: linear}
result: {fitness: 1.3547189936017752, distance: 3.5914459228515625, energy: 3578.7630867996595, generation: 28, seed: 9001,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
