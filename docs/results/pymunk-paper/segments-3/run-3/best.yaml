format: creepture-genome/2
segments: 3
weights:
- [-1, -1, 1, -1, 0, 0]
- [1, -1, 0, -1, 1, 0]
- [0, 0, 1, 0, 1, 0]
- [0, 0, -1, 1, 0, 1]
- [1, 1, -1, 0, 1, -1]
- [1, -1, -1, 0, 0, 0]
initial_state:
- [0.5128184215282174, -0.29612058271916464, 0.922877334444558, -0.5969369893326624]
- [0.0629299077365714, 0.8432990537880978, -0.7258644217478931, 0.49225537749726456]
- [-0.5209114586001005, 0.7072075589066016, -0.6329850904209164, 0.16698279438443064]
- [-0.03163466278839544, -0.8121888695240383, -0.19247581755488707, -0.8747279171230897]
- [0.5416038854210838, -0.047671044818174524, -0.9377333952620978, 0.8201372614626169]
- [-0.1331333486533776, 0.5496803470661702, -0.3848625370156838, -0.933373474922899]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 5940847508894668278}
  body: {engine: pymunk, segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 43.00242710564894, distance: 45.10715366929054, energy: 1262.835938184961, generation: 47, seed: 5940847508894668278}
