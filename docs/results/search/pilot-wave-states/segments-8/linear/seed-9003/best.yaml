format: creepture-genome/2
segments: 8
weights:
- [1, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, -1, -1, -1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [1, 0, 0, 0, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, -1, -1, -1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 1, 0, 0, 0, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, -1, -1, -1, 0, 1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 1, 0, 0, 0, -1, -1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, -1, -1, -1, 0, 1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 1, 0, 0, 0, -1, -1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, -1, -1, -1, 0, 1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, -1, -1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, -1, -1, 0, 1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, -1, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, -1, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]
initial_state:
- [0.966, 0.396, 0.62, 0.967]
- [0.377, -0.541, -0.157, 0.397]
- [0.8844285714285715, 0.2475714285714286, 0.5005714285714287, 0.9317142857142857]
- [0.398, -0.3940000000000001, -0.15485714285714286, 0.4511428571428572]
- [0.8028571428571428, 0.09914285714285714, 0.3811428571428571, 0.8964285714285714]
- [0.41900000000000004, -0.24700000000000003, -0.1527142857142857, 0.5052857142857143]
- [0.7212857142857142, -0.049285714285714294, 0.2617142857142857, 0.861142857142857]
- [0.43999999999999995, -0.10000000000000003, -0.15057142857142855, 0.5594285714285714]
- [0.6397142857142857, -0.1977142857142857, 0.14228571428571432, 0.8258571428571428]
- [0.461, 0.04699999999999996, -0.1484285714285714, 0.6135714285714285]
- [0.558142857142857, -0.34614285714285714, 0.022857142857142854, 0.7905714285714285]
- [0.48200000000000004, 0.194, -0.14628571428571427, 0.6677142857142857]
- [0.47657142857142865, -0.49457142857142855, -0.09657142857142853, 0.7552857142857143]
- [0.503, 0.34099999999999997, -0.14414285714285713, 0.7218571428571429]
- [0.395, -0.643, -0.216, 0.72]
- [0.524, 0.488, -0.142, 0.776]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 30, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 9003}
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
result: {fitness: -0.9185108543530514, distance: 1.1860504150390625, energy: 3367.2980310273824, generation: 21, seed: 9003,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
