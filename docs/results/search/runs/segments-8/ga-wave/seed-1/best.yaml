format: creepture-genome/2
segments: 8
weights:
- [-1, 1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [1, 1, -1, 1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, -1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 1, 1, -1, 1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 1, 1, -1, 1, 0, -1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 1, 1, -1, 1, 0, -1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 1, 1, -1, 1, 0, -1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, -1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, -1, 1, 0, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, -1, 1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1]
initial_state:
- [-0.121, -0.955, -0.034, 0.57]
- [0.263, -0.348, -0.495, 0.816]
- [0.01742857142857142, -0.7277142857142858, 0.03742857142857142, 0.5577142857142857]
- [0.14400000000000002, -0.3877142857142857, -0.4286142857142857, 0.72036]
- [0.15585714285714286, -0.5004285714285714, 0.10885714285714286, 0.5454285714285714]
- [0.025000000000000022, -0.4274285714285714, -0.36222857142857146, 0.6247199999999999]
- [0.29428571428571426, -0.27314285714285713, 0.18028571428571427, 0.5331428571428571]
- [-0.09399999999999997, -0.46714285714285714, -0.29584285714285713, 0.52908]
- [0.43271428571428566, -0.045857142857142874, 0.2517142857142857, 0.5208571428571428]
- [-0.21299999999999997, -0.5068571428571429, -0.22945714285714286, 0.43344]
- [0.5711428571428572, 0.18142857142857144, 0.3231428571428572, 0.5085714285714286]
- [-0.332, -0.5465714285714286, -0.1630714285714286, 0.3378]
- [0.7095714285714285, 0.4087142857142857, 0.3945714285714286, 0.4962857142857143]
- [-0.4509999999999999, -0.5862857142857143, -0.09668571428571432, 0.24216000000000001]
- [0.848, 0.636, 0.466, 0.484]
- [-0.57, -0.626, -0.0303, 0.14651999999999998]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 1}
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
result: {fitness: 4.183772343537964, distance: 6.3607330322265625, energy: 3483.137101901758, generation: 35, seed: 1, stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
