format: creepture-genome/2
segments: 8
weights:
- [1, 1, 1, 1, 1, 0, -1, 0, 0, -1, -1, 1, 0, 1, -1, 0]
- [-1, -1, -1, -1, -1, 0, -1, -1, 1, -1, 0, 0, 1, 1, 1, -1]
- [1, 0, 1, 0, 1, 0, 1, 1, 1, 0, 0, -1, 1, 0, -1, 1]
- [-1, 0, 0, -1, 1, 1, -1, 0, 0, -1, 1, 0, -1, -1, -1, -1]
- [-1, -1, -1, 0, 0, 1, 0, -1, 1, -1, 0, -1, 0, 0, 0, 0]
- [-1, 1, 0, 1, 1, -1, 0, -1, 0, 1, 0, 1, 0, -1, 1, -1]
- [0, 1, 1, 0, -1, -1, 1, 0, 1, 1, 0, -1, 1, 1, -1, 0]
- [0, -1, -1, -1, -1, 0, -1, 0, -1, -1, -1, 1, 1, -1, -1, -1]
- [0, -1, -1, -1, 1, -1, 1, -1, 0, -1, 1, 0, 1, 1, 1, 0]
- [0, 1, 0, 0, 0, -1, 1, -1, 1, 0, -1, 0, -1, -1, 1, 0]
- [1, 1, 0, 1, 0, -1, -1, -1, 0, -1, 1, 1, -1, 1, 1, 0]
- [0, 0, 1, 0, -1, -1, 1, -1, 1, 1, 1, 0, -1, -1, -1, 1]
- [1, -1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, 1, 0, 1, 0]
- [1, 0, -1, 1, 1, -1, 0, 0, -1, 0, 0, 0, 0, -1, 1, 1]
- [1, 0, 1, 1, -1, 0, 1, 1, 0, -1, 1, 1, -1, -1, 0, 1]
- [-1, 1, 0, -1, 1, -1, 1, 0, 0, -1, 0, 1, -1, 0, 1, 0]
initial_state:
- [0.238, 0.498, 0.98, 0.533]
- [-0.413, 0.203, 0.607, -0.313]
- [0.14543999999999999, 0.143, 0.71407, 0.602]
- [0.073, 0.969, -0.577, -0.20196]
- [0.29007, 0.203, -0.525, -0.802]
- [-0.907, 0.051, -0.808, -0.584]
- [-0.345, 0.299, -0.204, 0.739]
- [-0.613, -0.52, -0.423, -0.134]
- [0.227, 0.858, -0.081, 0.301]
- [0.257, 0.532, -0.86427, -0.032]
- [-0.43, 0.319, -0.083, 0.572]
- [-0.69795, 0.954, -0.27, 0.547]
- [-0.152, 0.813, 0.568, 0.574]
- [0.59697, -0.54742, -0.459, -0.757]
- [-0.181, 0.132, -0.725274, 0.939]
- [0.094, 0.612, 0.435, 0.404]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3}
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
  genome: {encoding: direct, wave_states: linear}
result: {fitness: 39.00102242012634, distance: 41.12248992919922, energy: 3394.348014516602, generation: 147, seed: 3, stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
