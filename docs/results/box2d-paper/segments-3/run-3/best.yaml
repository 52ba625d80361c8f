format: creepture-genome/2
segments: 3
weights:
- [1, 1, 1, -1, -1, -1]
- [-1, -1, 1, 0, -1, 1]
- [-1, -1, 1, 0, 1, 1]
- [1, -1, -1, -1, 1, 0]
- [1, 0, -1, -1, 0, 0]
- [1, -1, 0, 1, 1, 0]
initial_state:
- [-0.2173769575361333, 0.44523355307546164, -0.800173555848819, -0.7336110282281143]
- [0.2845870117482906, -0.04049455254668666, 0.4346463141408037, 0.5167114331225036]
- [0.18583449066922575, 0.9312201059296592, 0.5119500338848406, -0.11971823653874294]
- [-0.5492726142895172, 0.831687318667867, 0.5461574893473445, -0.47843553240859116]
- [-0.41325771818351476, 0.15620123332382302, 0.021595019941438993, -0.49318181955744916]
- [-0.16859200086119294, 0.7471994782346969, 0.27624671464816747, -0.31778478591417036]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 5940847508894668278}
  body: {engine: box2d, segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0}
result: {fitness: 51.81822013865337, distance: 54.20279121398926, energy: 1430.7426452015316, generation: 88, seed: 5940847508894668278}
