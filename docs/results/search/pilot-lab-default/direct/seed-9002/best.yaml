format: creepture-genome/2
segments: 4
weights:
- [0, -1, -1, 1, 1, 1, 1, 1]
- [-1, -1, -1, -1, -1, -1, 1, 0]
- [-1, 0, 0, 0, -1, -1, -1, 0]
- [1, 1, 1, 1, -1, 0, 0, 0]
- [0, 0, -1, -1, 1, 1, 0, -1]
- [0, -1, 0, -1, 0, 1, 1, -1]
- [-1, 0, -1, 0, -1, -1, 1, 1]
- [0, 0, 0, 1, -1, 1, 1, 0]
initial_state:
- [-0.34392177645122485, 0.1736248153061301, 0.8463054012855338, -0.5461840554777722]
- [-0.8323607404296511, 0.7274220049945315, -0.7889016055272164, -0.6458387229923381]
- [0.0012785532736583338, -0.8139251857534446, 0.8293299426269672, 0.006619691321282817]
- [-0.9991196204932342, -0.5722843047912477, -0.6816245591006127, 0.23634795482846704]
- [0.8081467852194331, -0.43833047594199925, -0.8435149267308145, -0.403511533282068]
- [-0.12415112874981163, 0.7102161331546784, -0.519614574565495, -0.5559684474621829]
- [0.7827953059233753, -0.6252430441286067, 0.8797673450741491, -0.6697063001237005]
- [0.12896182333068656, 0.6259265665688535, 0.8997036289655173, -0.970086930244512]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 9002}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0}
  search: {algorithm: ga, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, emitters: 5, patience: 1, learning_rate: 0.1, sigma: 0.3, cma_population: 0,
    restart: none}
  genome: {encoding: direct, wave_states: alternate, switch_after: 0}
result: {fitness: 41.95127965649945, distance: 44.257431033160806, energy: 1844.9211013290856, generation: 99, seed: 9002,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
