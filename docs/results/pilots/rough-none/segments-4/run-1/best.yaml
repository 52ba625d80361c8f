format: creepture-genome/2
segments: 4
weights:
- [0, 1, 0, 0, -1, -1, 0, 0]
- [1, 1, 1, 1, -1, 1, -1, 1]
- [0, 0, 1, 1, 1, 0, 1, 0]
- [-1, 0, -1, 1, 1, 1, 1, 0]
- [1, 1, -1, 1, 0, 0, 1, 0]
- [0, 0, 0, -1, -1, 1, 1, 1]
- [-1, 1, -1, -1, -1, 0, 1, -1]
- [1, 0, 1, -1, -1, 0, 1, 0]
initial_state:
- [-0.16048697368901577, 0.34688540091478565, 0.4307264377929588, -0.974566678629533]
- [0.1597508807468691, -0.814042530795893, -0.5928334894800954, -0.27248613273604794]
- [-0.7101671231819005, -0.25498386449429833, 0.7455298627978987, 0.41941274967590103]
- [0.9034052435732953, 0.46381250700868315, 0.5222467304644653, 0.3094881450101379]
- [-0.7416821893797942, 0.5396755644351483, 0.4532074684683127, -0.5105243445990775]
- [-0.1389735987971991, 0.2587803206476582, -0.5541582101247395, -0.8658823387730453]
- [-0.6936212913284616, 0.06916929540790838, 0.6170100896707613, 0.1414696760367622]
- [-0.04877492439505393, 0.11472371986713686, -0.8975032914959925, -0.5519958856476848]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 8922514844421172322}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 50.657641812848304, distance: 63.895412874617044, energy: 5440.502360040203, generation: 48, seed: 8922514844421172322}
