format: creepture-genome/2
segments: 4
weights:
- [-1, 1, -1, 0, -1, 1, 0, 1]
- [1, 1, 1, 1, -1, -1, 1, -1]
- [-1, -1, -1, 1, -1, -1, 0, 0]
- [1, -1, 0, -1, 0, 0, 0, 0]
- [0, 0, -1, 0, 0, 0, 0, 1]
- [0, -1, 0, -1, -1, -1, 1, -1]
- [-1, -1, 1, 0, 0, 1, -1, -1]
- [-1, 1, 1, -1, 1, 1, 1, 0]
initial_state:
- [-0.48355433266517284, 0.6414316415098082, 0.7799745149670012, 0.2861473694630763]
- [0.8203356745119721, -0.2874932200583664, -0.15558313475152089, -0.1439446483120862]
- [0.2677951211879208, -0.6732769111309989, 0.047440977304795906, 0.5756835489289003]
- [-0.8279612138464707, -0.9425043683004175, 0.2280455446588927, -0.5967353251282562]
- [0.38143807957327835, -0.24352065836396486, -0.936596312946272, 0.07234791849111821]
- [0.04976157526365171, 0.5648868754277814, 0.2455671502144963, 0.8272455710773668]
- [0.9138865266402993, -0.006202993458787498, 0.5314180059243965, -0.5839503193663766]
- [-0.9415328666004545, -0.005765954446775211, -0.9097757411629936, 0.22661462688978568]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 100, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 4868251178854234535}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0}
result: {fitness: 85.29750624515181, distance: 102.63552248711889, energy: 5421.319545019924, generation: 38, seed: 4868251178854234535}
