format: creepture-genome/2
segments: 4
weights:
- [-1, 1, 0, 0, -1, 1, 0, -1]
- [0, -1, 1, 0, 0, 0, 0, 0]
- [-1, 0, -1, 1, -1, 0, 0, 0]
- [-1, 0, -1, 1, 1, 0, 0, 0]
- [0, 0, -1, 0, -1, 1, -1, 0]
- [0, -1, -1, -1, 0, 0, 1, 1]
- [0, 0, 0, 0, -1, 1, -1, 0]
- [0, 1, 0, 0, -1, -1, 0, 0]
initial_state:
- [0.12062147753096272, 0.5381498279834085, -0.00920953381619638, -0.8333233650668246]
- [0.4625695801152787, -0.03610482853067798, 0.2629867236677054, -0.3540970573962137]
- [-0.013836430100934006, -0.9448746429378874, 0.07006404272981936, -0.053272216004812335]
- [0.9660416748864161, -0.5973444870887192, -0.4405994999423259, -0.3267232135453189]
- [0.12062147753096272, 0.5325300690439058, -0.00920953381619638, -0.8430746472593471]
- [0.4625695801152787, -0.03610482853067798, 0.2618596398570454, -0.34660315821759685]
- [-0.0068460116163547614, -0.9448746429378874, 0.07368882057905296, 0.5152459003913168]
- [-0.6801565802979506, -0.2909445226224223, -0.3516519715710959, -0.8780169608359099]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 9003, elite_fitness: latest}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0, jitter_draw: fixed, jitter_seed: 0}
  search: {algorithm: ga, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, emitters: 5, patience: 1, learning_rate: 0.1, sigma: 0.3, cma_population: 0,
    restart: none}
  genome: {encoding: wave, wave_states: alternate, switch_after: 75, switch_from: population, switch_patience: 15}
result: {fitness: 40.74401400353395, distance: 43.25799724902432, energy: 2011.1865963922985, generation: 148, seed: 9003,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
