format: creepture-genome/2
segments: 4
weights:
- [1, 0, -1, -1, 0, -1, 1, 1]
- [-1, 0, -1, 1, 1, 1, -1, 0]
- [1, 1, 0, 0, 1, -1, 0, -1]
- [0, 1, 1, 0, 1, 1, -1, 0]
- [0, -1, -1, -1, 0, -1, -1, -1]
- [0, 0, -1, -1, 0, -1, 0, -1]
- [0, 0, 0, -1, 0, 0, 1, -1]
- [0, 0, -1, -1, 0, 1, 0, -1]
initial_state:
- [0.3300742440760118, 0.577221552759204, -0.5541766734312565, 0.9684797007740653]
- [0.6756198144465558, 0.7576351409954477, -0.9553134339156895, 0.2661625160902923]
- [-0.7791159669217393, 0.5501404225684067, 0.37734981501304676, -0.3432038115536538]
- [0.6151122020772866, 0.49345945947850217, 0.618080013292054, -0.5021974327935647]
- [0.23406785575214184, -0.5269032500501272, 0.9277409909278067, -0.4601735125886819]
- [-0.04813105277138918, -0.8978666846065333, -0.12949685402097796, 0.6390344208829603]
- [-0.2144894620772017, -0.46679911241208205, -0.47498309622716717, 0.16307293963250238]
- [-0.04363487994044595, -0.27820582887321815, -0.4790690287766724, 0.10340322444848236]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 1118103096167917567}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0}
result: {fitness: 38.598598969943225, distance: 40.8608512878418, energy: 1809.8018543188564, generation: 111, seed: 1118103096167917567}
