format: creepture-genome/2
segments: 3
weights:
- [-1, 1, 0, -1, 0, 1]
- [-1, -1, 1, 0, -1, -1]
- [1, -1, 1, 1, -1, 1]
- [1, 0, 1, 1, 0, 0]
- [1, 1, -1, -1, 0, 1]
- [1, -1, 0, 0, 0, 0]
initial_state:
- [-0.882, -0.484, 0.95832, -0.95634]
- [0.014, 0.134, 0.226, 0.816]
- [0.439, 0.971, -0.399, 0.183]
- [-0.80295, 0.548, 0.201, -0.9665699999999999]
- [-0.03, 0.096, 0.678, 0.952]
- [0.97911, 0.789, -0.51, 0.261]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 5940847508894668278}
  body: {engine: box2d, segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 66.91409084503772, distance: 69.22577095031738, energy: 1387.0080631677997, generation: 137, seed: 5940847508894668278}
