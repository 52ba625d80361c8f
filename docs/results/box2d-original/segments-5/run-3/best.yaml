format: creepture-genome/2
segments: 5
weights:
- [1, 1, -1, -1, 1, 0, 0, 1, 1, -1]
- [0, 1, -1, 0, -1, -1, 1, 0, -1, 1]
- [-1, -1, -1, 1, 1, 1, -1, 1, -1, 0]
- [1, -1, 1, 0, 0, -1, 1, 0, 0, 1]
- [-1, -1, -1, -1, 0, -1, -1, -1, 0, -1]
- [0, 1, 0, 1, 0, 0, 1, -1, -1, 0]
- [0, -1, 1, 0, -1, 0, 0, 1, -1, -1]
- [1, -1, 0, -1, 0, -1, -1, -1, 1, 1]
- [1, -1, -1, -1, 1, 0, -1, 1, 1, -1]
- [-1, -1, 1, 0, -1, -1, -1, 1, 0, -1]
initial_state:
- [0.212, -0.327, -0.802, 0.729]
- [0.836, 0.375, -0.359, 0.914]
- [-0.022, 0.98374, -0.239, 0.029]
- [0.622, 0.571, -0.008, -0.646]
- [-0.891, 0.36333, -0.905, -0.52371]
- [-0.775, -0.31779, 0.457, -0.48075999999999997]
- [-0.809, -0.907, -0.927, 0.76558]
- [0.656, -0.574, -0.08514, 0.323]
- [-0.087, 0.587, -0.408, 0.316]
- [-0.88274, 0.787, -0.539, 0.249]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 4214997198930246686}
  body: {engine: box2d, segments: 5, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 48.35927076108086, distance: 50.71769714355469, energy: 2358.4263824738305, generation: 116, seed: 4214997198930246686}
