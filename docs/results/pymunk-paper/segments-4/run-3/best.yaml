format: creepture-genome/2
segments: 4
weights:
- [-1, 0, -1, 0, 0, 0, -1, -1]
- [0, -1, 1, -1, 0, 0, 0, -1]
- [1, 1, 1, 1, -1, -1, -1, -1]
- [1, -1, -1, 0, 1, 0, -1, 1]
- [0, 1, -1, 1, 0, -1, 1, 0]
- [-1, 0, 0, 0, 1, 1, 1, 0]
- [1, 0, 0, 0, -1, 0, 0, -1]
- [1, 1, 0, -1, -1, 0, 0, -1]
initial_state:
- [0.9279221978118212, -0.2693485650300842, -0.26136591537044823, -0.27893368886822467]
- [-0.7540777881889271, -0.2454430483139701, -0.7502689266223016, 0.6161120225625127]
- [-0.37110091516524757, -0.8115766219016606, -0.8791323317424373, 0.16341765198352487]
- [-0.5683254744452158, 0.9332588602680597, 0.40584804376543127, 0.8832862450129564]
- [0.32489333122044983, 0.6594732121049742, 0.10929888443734592, -0.9797251328726881]
- [-0.7786934005821435, -0.40143579053872547, 0.19379113539276235, -0.8561916000006584]
- [-0.5985437531024932, 0.11462371877559754, 0.249497154711308, 0.9909581950867761]
- [-0.8272736809803078, 0.08590359461611924, -0.20115781964707197, -0.6865078443563706]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 1118103096167917567}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 38.912930809946275, distance: 41.27016960508691, energy: 1885.7910361125116, generation: 121, seed: 1118103096167917567}
