format: creepture-genome/2
segments: 4
weights:
- [-1, -1, 1, -1, 1, 0, -1, -1]
- [0, 0, 1, 0, -1, 1, -1, 0]
- [0, 0, 1, 0, -1, -1, 1, -1]
- [-1, 0, -1, 1, -1, 1, 1, -1]
- [0, -1, 0, -1, -1, 1, 0, 1]
- [1, 1, 1, 1, 0, 0, 0, -1]
- [1, -1, 1, 0, -1, 1, 0, 0]
- [-1, 0, 1, 1, 0, 1, 1, -1]
initial_state:
- [0.3870481508693744, -0.8399504455657938, 0.6984536583950565, -0.736861422646715]
- [-0.45225572579571316, -0.029243934490406298, -0.3075859678486881, -0.4493570667172093]
- [0.5373791128945766, -0.2391356270797509, -0.08044697528257982, 0.9705669781403032]
- [-0.9858434550336854, -0.22946175636366295, -0.6034525600403424, -0.4598187145781296]
- [0.09044600617672138, -0.4280378278564896, -0.8822535228412898, -0.40452532141395814]
- [-0.2011487143195878, 0.2596965706867267, 0.21230055790245106, 0.12310726324914256]
- [-0.2839324492825326, -0.42546610119604567, 0.1392108871097757, 0.6463518705124387]
- [0.9643120937745245, 0.19848705789845544, 0.3731640910524179, 0.7596079407761385]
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
result: {fitness: 19.48068648473918, distance: 32.50817087276035, energy: 5530.975387875384, generation: 4, seed: 8922514844421172322}
