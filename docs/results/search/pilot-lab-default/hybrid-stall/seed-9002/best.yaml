format: creepture-genome/2
segments: 4
weights:
- [1, -1, 0, 1, 0, 1, 1, 1]
- [0, 1, 1, 1, 0, 0, -1, 0]
- [-1, 0, -1, 1, 0, -1, 0, 1]
- [0, 0, 0, 0, 1, -1, 0, 0]
- [0, 0, -1, -1, 0, 0, -1, -1]
- [0, -1, 0, -1, -1, -1, 0, 0]
- [0, -1, -1, 0, -1, -1, -1, 1]
- [0, 0, 0, 0, 1, -1, 1, 1]
initial_state:
- [-0.2905179943753278, -0.9147558167601885, 0.265814612055955, -0.7357896246398568]
- [-0.9343988212467085, -0.7994956346471105, -0.7709099646866184, -0.44693903620508374]
- [-0.7581478210236974, -0.36746271057283053, -0.8093883342046015, -0.8457083732810098]
- [-0.8267622147108343, -0.02392241520804106, 0.1665822878310888, 0.7280849990278161]
- [-0.29418694225109776, -0.9078193215161392, 0.33433105604340085, 0.097881947288169]
- [0.4738771161256936, -0.3991326731612721, 0.25198635631959637, 0.014083352459941712]
- [0.6027206405414077, 0.22523106982900307, -0.818097191091068, 0.20318218240480374]
- [-0.14659280845385136, -0.02719688745124159, -0.20517210407909986, -0.9617557656539545]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 9002, elite_fitness: latest}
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
result: {fitness: 45.176003248252854, distance: 47.523266545160205, energy: 1877.81063752588, generation: 120, seed: 9002,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
