format: creepture-genome/2
segments: 4
weights:
- [-1, -1, -1, -1, 0, 0, -1, 0]
- [1, 1, -1, 1, 0, 1, 0, -1]
- [1, 0, 1, 1, -1, -1, 0, -1]
- [1, 1, 0, 0, 0, -1, 1, -1]
- [0, 0, -1, -1, 1, 1, -1, 0]
- [1, 0, -1, 1, -1, -1, -1, -1]
- [1, 1, 0, 1, 0, 0, 0, 1]
- [-1, 1, 1, 1, 1, 0, 0, 1]
initial_state:
- [-0.3940998596367169, -0.6586676464282899, -0.5607734929827277, 0.9408729744005402]
- [0.6473432775016761, 0.9533813910542996, -0.29718519373535895, -0.5358929197370239]
- [0.4744727023063695, 0.07126507593956426, -0.454157382709213, -0.8298992154982108]
- [0.5132015210073013, -0.03186506274121097, 0.18473341594824988, -0.8417005237351781]
- [0.5448507921011231, 0.16571402510366862, 0.7932970133528336, -0.7097360898781058]
- [-0.4730675953215482, -0.6142593388372533, 0.20331663836612957, 0.6375083660417789]
- [-0.28257454479992955, -0.8348933954792996, 0.033056332832326785, -0.060729457532919584]
- [0.7881764434921933, -0.5734497254614287, -0.9010151102938011, -0.06677963576526924]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 4868251178854234535}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 27.10617868226965, distance: 35.543661599029186, energy: 5385.70260052059, generation: 17, seed: 4868251178854234535}
