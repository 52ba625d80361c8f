format: creepture-genome/2
segments: 8
weights:
- [-1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [1, 1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [-1, 0, 0, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 1, 1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, -1, 0, 0, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 1, 1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, -1, 0, 0, 1, -1, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 1, 1, 0, -1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, -1, 0, 0, 1, -1, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, -1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 1, -1, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, -1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 1, -1, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 1]
initial_state:
- [0.343, -0.31209, -0.801, 0.45]
- [-0.785, -0.088, -0.137, 0.785]
- [0.33471428571428574, -0.1455057142857143, -0.6328571428571429, 0.4397142857142857]
- [-0.7708571428571429, -0.06885714285714285, -0.1472857142857143, 0.6814285714285715]
- [0.32642857142857146, 0.021078571428571446, -0.46471428571428575, 0.42942857142857144]
- [-0.7567142857142857, -0.04971428571428572, -0.15757142857142858, 0.5778571428571428]
- [0.3181428571428571, 0.18766285714285716, -0.2965714285714286, 0.41914285714285715]
- [-0.7425714285714285, -0.03057142857142857, -0.16785714285714287, 0.47428571428571425]
- [0.30985714285714283, 0.35424714285714287, -0.12842857142857145, 0.40885714285714286]
- [-0.7284285714285714, -0.01142857142857143, -0.17814285714285713, 0.3707142857142858]
- [0.3015714285714286, 0.5208314285714286, 0.0397142857142857, 0.3985714285714286]
- [-0.7142857142857143, 0.007714285714285715, -0.18842857142857142, 0.2671428571428571]
- [0.29328571428571426, 0.6874157142857142, 0.2078571428571428, 0.38828571428571435]
- [-0.7001428571428572, 0.02685714285714285, -0.1987142857142857, 0.1635714285714286]
- [0.285, 0.854, 0.376, 0.378]
- [-0.686, 0.046, -0.209, 0.06]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 30, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 9002}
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
result: {fitness: 1.2039237835870575, distance: 3.2520523071289062, energy: 3277.005637666958, generation: 28, seed: 9002,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
