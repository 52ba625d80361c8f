format: creepture-genome/2
segments: 8
weights:
- [1, 1, 0, -1, 0, 1, -1, -1, 0, 1, -1, 1, 1, -1, 1, -1]
- [0, 1, 1, -1, 0, -1, 0, 0, 0, -1, -1, -1, 1, -1, 0, -1]
- [0, 0, 1, 0, 0, -1, 0, -1, -1, -1, 0, -1, 0, 1, 0, 0]
- [-1, 0, 1, 0, 1, 0, -1, 0, 0, 0, -1, 1, 1, 1, 0, 0]
- [-1, -1, 0, 0, 1, -1, -1, 1, 0, 1, -1, 1, 0, -1, 0, 0]
- [1, -1, 0, -1, 0, -1, 0, 0, 0, 0, 1, 0, 0, 1, 0, -1]
- [1, -1, -1, 1, 0, 1, 1, 0, -1, -1, -1, 1, 0, -1, 0, -1]
- [-1, 0, 0, 0, 1, 0, 0, 1, 1, -1, -1, 1, -1, 0, 0, 0]
- [-1, -1, 0, 0, 0, 0, 1, 1, 1, 1, -1, -1, 1, 1, -1, 1]
- [0, 0, 1, -1, 0, 1, -1, 1, -1, 0, 1, -1, -1, 1, 1, 0]
- [1, -1, 1, -1, 1, -1, -1, 0, 0, -1, -1, 1, -1, 0, 1, 0]
- [1, 1, 1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 1, -1, 0, -1]
- [1, 0, 0, 1, 0, -1, -1, 1, 1, 1, 1, -1, 1, 1, 1, -1]
- [-1, 0, 1, 0, 0, 0, 1, 0, -1, 1, 1, 0, 0, 1, 1, -1]
- [1, 0, 1, 0, -1, 1, 0, 0, 1, -1, 0, 1, -1, 0, 1, -1]
- [0, 1, 1, 1, -1, 0, 0, 0, -1, 1, 0, 1, 1, 1, 0, 1]
initial_state:
- [-0.331, 0.316, 0.001, -0.282]
- [0.115, -0.215, 0.248, 0.231]
- [0.764, 0.01, -0.076, -0.488]
- [-0.38, 0.29, -0.208, -0.447]
- [-0.631, -0.801, 0.128, 0.123]
- [0.086, -0.635, -0.338, 0.027]
- [0.609, -0.42, -0.437, -0.796]
- [0.63, 0.338, 0.293, 0.866]
- [-0.179, -0.041, -0.753, 0.706]
- [0.258, 0.93, -0.317, -0.064]
- [0.05, 0.29, 0.037, -0.275]
- [0.051, -0.325, -0.786, 0.865]
- [-0.858, -0.47, 0.623, 0.257]
- [-0.2, -0.373, 0.353, -0.261]
- [0.315, 0.062, -0.44, -0.484]
- [0.522, -0.391, 0.401, 0.463]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 552, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 9001, elite_fitness: latest}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0, jitter_draw: fixed, jitter_seed: 0}
  search: {algorithm: cma-es, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, emitters: 5, patience: 1, learning_rate: 0.1, sigma: 0.3, cma_population: 0,
    restart: none}
  genome: {encoding: wave, wave_states: alternate, switch_after: 150, switch_from: population, switch_patience: 0}
result: {fitness: 27.22445276755342, distance: 29.4757080078125, energy: 3602.0083844145283, generation: 250, seed: 9001,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
