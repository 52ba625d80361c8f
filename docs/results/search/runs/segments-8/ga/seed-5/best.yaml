format: creepture-genome/2
segments: 8
weights:
- [0, 1, -1, -1, 0, 1, -1, 1, 0, -1, 0, -1, -1, 0, -1, 0]
- [0, 1, 0, -1, 1, 1, 0, 0, 0, 1, 1, 1, 1, 0, -1, 1]
- [0, -1, 1, -1, 1, 1, 1, 1, 1, 0, -1, 1, 1, 1, 1, 1]
- [0, 0, 1, 0, -1, 1, -1, 0, 0, -1, -1, 1, 0, 1, 1, -1]
- [1, 0, 0, 1, 1, 0, -1, 1, 0, 0, 1, -1, 0, -1, 0, -1]
- [1, -1, 0, 1, -1, 1, 1, 1, 0, -1, -1, 1, -1, -1, -1, 0]
- [0, -1, -1, -1, 0, -1, -1, 1, -1, -1, -1, 1, 0, 0, 1, 0]
- [-1, 1, 1, 1, -1, -1, 1, -1, 1, -1, -1, -1, -1, 1, -1, 0]
- [-1, -1, 1, -1, 0, 0, -1, -1, 0, 1, 0, 0, 1, 0, 0, 1]
- [0, 1, 0, 1, 0, 0, 0, -1, 1, 1, 1, -1, 1, 1, 0, 0]
- [-1, 0, 1, 0, 1, -1, 0, -1, -1, -1, 1, 1, 0, 1, -1, 0]
- [0, -1, -1, 1, 0, 0, 0, 1, 0, 1, -1, 0, 1, 0, 0, 0]
- [0, -1, 0, -1, -1, -1, 0, 0, 0, 0, -1, 1, 0, 1, 1, 0]
- [-1, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 1]
- [-1, 1, -1, 0, -1, 1, 0, -1, 0, -1, 0, -1, 1, 0, 1, 0]
- [1, -1, -1, 1, 1, -1, 0, 1, -1, 1, 0, -1, -1, -1, -1, 0]
initial_state:
- [0.194, 0.468, -0.183, -0.921]
- [0.76, -0.557, 0.937, -0.573]
- [-0.5549344, -0.312, -0.323, -0.46157000000000004]
- [0.387, 0.062, -0.385071489, 0.503]
- [0.901, -0.583, -0.06, 0.434]
- [-0.566, -0.316, 0.895, 0.154]
- [-0.682, 0.74134, 0.338, -0.64251]
- [-0.301, 0.324, 0.72215, -0.779]
- [0.895, 0.834, 0.619, 0.907]
- [-0.04554, -0.094, 0.571, 0.838]
- [0.807, -0.778, -0.98374, 0.341345862]
- [0.531, -0.485, -0.782, 0.11088]
- [-0.67266, 0.686, -0.175, 0.063]
- [0.162, 0.097, -0.423, -0.57]
- [0.20393999999999998, 0.318, -0.978, 0.7403299999999999]
- [-0.453, 0.501, 0.7, -0.60192]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 5}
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
result: {fitness: 23.553392614604125, distance: 25.8486328125, energy: 3672.384316633399, generation: 136, seed: 5, stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
