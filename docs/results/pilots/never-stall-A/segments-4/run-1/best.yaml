format: creepture-genome/2
segments: 4
weights:
- [1, 1, -1, -1, 1, 0, 1, 0]
- [-1, 0, -1, 0, 1, -1, 0, 0]
- [0, -1, 1, 1, 1, 0, 0, -1]
- [0, 0, -1, 1, 1, 0, -1, -1]
- [1, 0, 0, 0, -1, 0, 0, 1]
- [1, -1, 0, -1, -1, 0, 0, 1]
- [1, 1, 1, 1, -1, -1, 1, 1]
- [-1, 0, 1, -1, 1, -1, 0, 0]
initial_state:
- [-0.8611571956522454, -0.05158042105741325, 0.5072184459874016, 0.31547841733415183]
- [-0.41187307827483033, -0.8083234949639144, -0.40877774393658717, 0.9311394402068588]
- [0.24934312490769478, -0.35253441945106007, -0.5247510023937221, -0.578019746172]
- [-0.05113619878191934, 0.37803170541396036, 0.9799575143604295, 0.909868551839129]
- [-0.16392949573053905, 0.1799385429843552, -0.23813322407602405, 0.3565022878573539]
- [0.059770975046567316, -0.3516482131361288, 0.5958994559234141, -0.10451110852558011]
- [-0.21205972115212735, 0.27423138660703034, 0.9249482562408073, -0.8890529597752537]
- [-0.009171082502771162, -0.7887744852642817, 0.10116438006084937, 0.5078458612228745]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 100, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 8922514844421172322}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0}
result: {fitness: 59.051100613271295, distance: 70.13902439509559, energy: 5427.438626004632, generation: 71, seed: 8922514844421172322}
