format: creepture-genome/2
segments: 4
weights:
- [1, 0, -1, 0, 0, 1, 0, 1]
- [0, 1, 0, -1, -1, 1, 1, 0]
- [1, 1, 0, 1, -1, 0, 0, -1]
- [1, -1, -1, 1, 1, -1, -1, -1]
- [0, -1, 0, -1, 0, 1, -1, 1]
- [-1, 1, 0, -1, -1, -1, 1, 1]
- [-1, 1, 1, 0, 0, -1, 0, 0]
- [0, 0, 0, -1, 1, 1, 1, -1]
initial_state:
- [0.442, 0.932, 0.177, -0.857]
- [-0.649, 0.2675673, 0.655, 0.879]
- [-0.811, 0.154, -0.539, 0.8599140000000001]
- [0.59, 0.318, -0.98778, 0.563]
- [-0.00404, 0.747, -0.559, 0.37]
- [-0.98, 0.813, -0.19305, 0.031]
- [-0.792, 0.341, 0.355, 0.671]
- [0.683, 0.309, -0.361, -0.6888200000000001]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 1118103096167917567}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 56.33656068925304, distance: 58.63669967651367, energy: 1840.1111898085035, generation: 146, seed: 1118103096167917567}
