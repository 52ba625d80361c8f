format: creepture-genome/2
segments: 5
weights:
- [-1, 0, 0, 1, 1, 1, 1, -1, -1, 0]
- [-1, 1, 0, -1, 0, -1, -1, -1, 0, 1]
- [0, 0, 1, 1, -1, 0, 0, 0, 1, 0]
- [-1, 0, -1, -1, 0, -1, -1, 1, 1, 0]
- [0, 1, -1, 1, 1, 1, -1, 1, 0, 0]
- [1, -1, -1, -1, 0, -1, 1, 0, -1, 0]
- [0, -1, -1, 0, 0, -1, 1, 0, -1, 0]
- [0, 1, 1, 1, 0, 1, -1, 0, 1, 0]
- [1, 1, 1, 0, 1, 1, 0, 0, -1, 0]
- [-1, 0, 0, 0, 0, -1, -1, 0, 1, 0]
initial_state:
- [-0.50096, -0.494, 0.111, -0.736]
- [-0.879, 0.171, -0.056, -0.5900202]
- [0.48608999999999997, 0.964, 0.64, 0.243]
- [-0.911, 0.256, -0.896, -0.677]
- [0.771, -0.369, 0.954, 0.887]
- [-0.555, 0.101, 0.5139486000000001, 0.673]
- [-0.66627, -0.7898200000000001, 0.792, 0.6]
- [0.836, -0.512, -0.84032, 0.203]
- [-0.727, 0.6553800000000001, -0.549, 0.371]
- [0.851, -0.825, 0.834, -0.03762]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 6682198407787082470}
  body: {engine: box2d, segments: 5, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 43.184973945110656, distance: 45.537109375, energy: 2352.1354298893443, generation: 150, seed: 6682198407787082470}
