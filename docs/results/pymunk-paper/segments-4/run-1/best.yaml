format: creepture-genome/2
segments: 4
weights:
- [-1, -1, 0, 0, 0, 1, -1, 1]
- [1, 1, 0, 0, 0, -1, 1, 1]
- [1, 1, -1, 1, 0, -1, 1, -1]
- [1, -1, 0, -1, 1, 0, 0, -1]
- [-1, 0, -1, -1, 1, 1, -1, 0]
- [0, 0, 1, -1, 0, 1, 1, 1]
- [0, 0, -1, 1, -1, -1, -1, 0]
- [-1, 0, -1, -1, -1, -1, 0, -1]
initial_state:
- [0.8161151069313849, -0.128492920309054, -0.14175039078938556, -0.40888167962283606]
- [-0.6897475111823141, -0.555235123367643, 0.07945336509397737, 0.5138740441416844]
- [0.2287455401559578, 0.7635522140475333, -0.5704855399891413, -0.7272557640045461]
- [-0.9525310674476875, 0.6378455383460988, 0.9243778074823286, -0.7388494492836715]
- [-0.18359183056988204, 0.014687727607211265, -0.1493259081936912, -0.9846317355694956]
- [-0.29198198685121435, -0.45849478857532255, 0.9988355910430887, -0.5331015986589911]
- [-0.6206368206555187, -0.6299060418270859, 0.20114844392445416, 0.3547336372206108]
- [0.2381105734653196, -0.5119816446445467, 0.46823420404039096, -0.14380236346522093]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 560139479038078612}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 47.114686098535124, distance: 49.58553424280672, energy: 1976.6785154172817, generation: 149, seed: 560139479038078612}
