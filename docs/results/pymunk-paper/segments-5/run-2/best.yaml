format: creepture-genome/2
segments: 5
weights:
- [1, 1, 1, 1, 0, 0, 0, -1, 1, 0]
- [-1, 1, 1, 0, -1, 0, 0, 0, 1, 1]
- [1, -1, 1, -1, 0, -1, 0, 0, 0, -1]
- [-1, -1, -1, 1, -1, -1, -1, -1, 1, 0]
- [-1, -1, 1, -1, -1, -1, 0, 0, -1, 1]
- [-1, 1, 0, -1, -1, -1, 0, -1, -1, 0]
- [1, 1, 1, -1, 1, -1, -1, 0, 0, 1]
- [-1, -1, 1, 0, 1, -1, 0, -1, 0, 0]
- [-1, 0, -1, 0, 0, -1, -1, 1, 0, -1]
- [0, 1, -1, 1, 0, -1, -1, 1, 1, 1]
initial_state:
- [-0.17182417436695868, -0.3225133157181166, 0.6617231226315254, -0.38427673087278647]
- [-0.11420796737404082, 0.38130094425000116, 0.527297254815021, -0.8905724091782758]
- [-0.9340515216080884, 0.5809542202965704, -0.22007316189857393, 0.8676403753930337]
- [-0.6171942115427009, -0.9509312305982727, -0.652868087925465, -0.14525213432100548]
- [0.8876556706076945, -0.649136001921947, -0.4253401185953864, 0.20897931159073196]
- [0.6477865987718225, -0.0725628583725637, -0.42556261772713777, 0.08371515830448881]
- [-0.26315562294824485, -0.5069569208053215, 0.9115861402064932, 0.9430395438610673]
- [-0.17623361271128624, -0.2186261366687688, -0.5826168638463977, 0.6877802961788725]
- [0.7227274556507732, -0.8710615960951791, -0.7679407340420358, 0.3674221906478634]
- [0.26786015334841173, 0.20412672405014132, 0.541380020862309, 0.6158233131044503]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 6682198407787082470}
  body: {engine: pymunk, segments: 5, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 30.206785138536684, distance: 32.58517056260401, energy: 2378.385424067329, generation: 134, seed: 6682198407787082470}
