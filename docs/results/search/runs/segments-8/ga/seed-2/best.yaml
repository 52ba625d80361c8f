format: creepture-genome/2
segments: 8
weights:
- [1, 1, 0, 1, 1, 0, -1, -1, 0, -1, 0, 1, -1, 1, -1, 1]
- [-1, 1, -1, 0, 0, 1, -1, 0, 0, -1, 0, -1, 0, 1, 0, 0]
- [-1, 0, 0, 0, -1, -1, 1, 0, 1, 0, 1, 1, -1, 1, 1, 1]
- [1, 1, 0, -1, 1, -1, -1, -1, -1, -1, 1, 0, 0, -1, 0, 0]
- [0, 0, -1, -1, -1, 1, 0, 0, 0, 0, 1, -1, 1, 0, -1, 1]
- [-1, 1, -1, -1, -1, -1, 1, 1, 0, 0, 0, -1, -1, 1, 0, -1]
- [0, 0, 1, -1, -1, -1, 1, 0, -1, 1, -1, 0, 1, 1, -1, 0]
- [1, 1, 0, -1, 1, 0, 0, 0, 0, 0, 0, 1, -1, 1, 1, 1]
- [-1, -1, 1, 0, 0, 1, -1, -1, 1, -1, 1, 1, 0, 0, 0, 1]
- [-1, 0, 1, 1, -1, 1, 0, 1, 1, 1, 1, -1, -1, -1, 0, 1]
- [-1, -1, 0, 1, 1, -1, -1, 1, -1, 1, 1, 1, 0, 0, 1, -1]
- [1, 1, 0, 1, 0, 1, 0, -1, 1, 0, 0, 0, 0, -1, 0, 0]
- [-1, -1, 0, -1, 0, -1, 0, -1, -1, 0, -1, -1, 1, 1, 1, -1]
- [-1, -1, 0, 1, -1, 0, 0, -1, 1, 1, 1, 1, 1, 0, 0, 1]
- [0, 1, 0, 0, 1, 1, 1, 1, -1, 1, -1, 0, 0, 0, 1, -1]
- [0, 0, 0, 0, 1, 1, -1, 1, 0, 1, -1, -1, -1, 1, 1, 1]
initial_state:
- [-0.38214000000000004, 0.3, -0.996, 0.578]
- [-0.35838, 0.035, -0.24, -0.653]
- [0.60499, -0.438, 0.175, -0.265]
- [0.773, -0.291, -0.653, 0.432]
- [0.868, -0.07227, -0.554, -0.476]
- [-0.125, -0.066, -0.469, -0.77]
- [0.84249, -0.631, -0.7187399999999999, 0.442]
- [0.097, 0.041, 0.804, -0.554]
- [0.678, 0.1825979, 0.827, 0.464]
- [-0.13332, -0.836, 0.31581, -0.191]
- [0.358, 0.667, -0.97768, -0.292]
- [-0.137, -0.44946, -0.446, -0.8281999999999999]
- [0.13, 0.34340000000000004, -0.655, -0.321]
- [-0.667, -0.29205, 0.801, 0.301]
- [0.422, -0.69, 0.769, 0.268]
- [-0.725, 0.07, 0.119, 0.632]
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
  genome: {encoding: direct}
result: {fitness: 21.942428372007218, distance: 24.262542724609375, energy: 3712.1829641634517, generation: 128, seed: 2,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
