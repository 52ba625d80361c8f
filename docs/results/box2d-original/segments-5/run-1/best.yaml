format: creepture-genome/2
segments: 5
weights:
- [-1, 1, 0, 1, 1, -1, 1, 1, 1, 0]
- [0, 1, 0, -1, 1, -1, 0, 1, -1, -1]
- [0, -1, 0, 1, -1, 1, -1, 1, -1, -1]
- [-1, 0, 1, 0, 1, 0, -1, -1, -1, -1]
- [-1, 1, 1, 1, 0, 1, 1, -1, 1, 0]
- [1, 1, 1, 1, 0, 0, 1, 1, 1, 0]
- [1, -1, 1, 1, -1, 0, 1, 1, 0, 1]
- [1, 1, 0, -1, 1, -1, 0, -1, 0, 1]
- [-1, -1, -1, 1, 0, 0, -1, 0, 0, 0]
- [0, 1, 0, 1, 0, -1, 1, 0, 0, -1]
initial_state:
- [-0.203, 0.825, 0.778, -0.46157000000000004]
- [-0.738, -0.192, 0.027, -0.158]
- [-0.9434699999999999, 0.382, 0.216, 0.066]
- [-0.073, 0.995, 0.836, -0.438]
- [0.922, 0.997, -0.977, 0.608]
- [0.983, 0.785, 0.42, 0.317]
- [0.648, 0.553, 0.093, -0.824]
- [-0.346, -0.222, 0.559, 0.945]
- [0.921, 0.214, 0.478, 0.746]
- [0.616, 0.32, -0.142, -0.748]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 4331931061779238879}
  body: {engine: box2d, segments: 5, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 42.125718248926596, distance: 44.330528259277344, energy: 2204.8100103507477, generation: 133, seed: 4331931061779238879}
