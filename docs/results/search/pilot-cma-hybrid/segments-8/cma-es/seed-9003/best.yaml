format: creepture-genome/2
segments: 8
weights:
- [1, 1, -1, -1, 0, 0, 1, 0, -1, 1, 1, -1, 0, 1, 0, -1]
- [-1, -1, 1, 0, -1, 1, 1, 1, 0, -1, 1, 1, 1, -1, 0, 1]
- [1, 1, -1, 0, 1, -1, -1, 0, -1, 0, 1, -1, 0, 0, 0, 0]
- [0, 0, -1, -1, 1, 1, 0, 1, -1, 1, 0, 0, 1, -1, 1, -1]
- [0, -1, 0, 0, -1, -1, 0, -1, 0, 0, 1, -1, -1, -1, -1, -1]
- [-1, -1, -1, 0, 1, 1, 1, -1, -1, 1, -1, 1, 0, 0, 0, 1]
- [0, 0, 1, -1, 1, -1, 0, 0, 0, 0, 0, 1, 1, 0, 1, -1]
- [0, 0, -1, -1, 0, 1, -1, -1, 0, -1, 0, 1, 0, 1, 0, 1]
- [0, 1, 1, -1, 1, -1, -1, -1, -1, 0, 1, 1, -1, 1, -1, 0]
- [0, -1, 0, 0, -1, 1, -1, 0, -1, 0, 0, 0, 0, -1, -1, -1]
- [1, 1, 0, 1, -1, 0, 0, 1, -1, -1, 1, 1, -1, -1, 1, 1]
- [1, 0, -1, -1, 0, 0, 0, -1, -1, 0, -1, 1, 1, 0, 1, 0]
- [1, 1, 1, -1, -1, 0, 0, -1, 0, 0, 0, -1, -1, 1, -1, -1]
- [1, 0, 1, 0, 0, -1, 0, 1, -1, 1, -1, -1, 0, 0, 1, 1]
- [-1, 0, -1, 1, -1, -1, 0, 0, -1, 1, 1, 1, -1, -1, 0, -1]
- [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, -1, 1, 0, 0]
initial_state:
- [0.305, 0.112, -0.308, -0.057]
- [0.397, 0.392, -0.496, 0.332]
- [-0.788, 0.218, -0.142, -0.849]
- [-0.274, -0.337, 0.519, -0.007]
- [-0.516, -0.53, 0.694, 0.485]
- [0.295, -0.799, 0.03, 0.106]
- [-0.027, -0.861, 0.429, -0.209]
- [-0.215, -0.309, -0.11, -0.014]
- [0.364, 0.445, -0.203, -0.095]
- [-0.644, 0.522, 0.242, 0.958]
- [-0.549, -0.301, -0.498, 0.63]
- [0.3, -0.315, 0.32, 0.326]
- [0.235, 0.517, -0.436, 0.425]
- [0.114, -0.017, 0.115, -0.798]
- [-0.049, 0.004, -0.649, 0.491]
- [0.482, 0.184, 0.837, -0.547]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 502, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 9003, elite_fitness: latest}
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
  genome: {encoding: direct, wave_states: alternate, switch_after: 0, switch_from: population, switch_patience: 0}
result: {fitness: 24.192181901260874, distance: 26.489532470703125, energy: 3675.7609111076013, generation: 185, seed: 9003,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
