format: creepture-genome/1
segments: 2
weights:
- [1, -1, 0, 1]
- [0, 0, 0, -1]
- [1, -1, -1, -1]
- [-1, 0, 0, 0]
initial_state:
- [-0.19238657844409288, 0.9070846801269781, 0.5870298198934989, 0.04044623895557953]
- [-0.3588524916214258, -0.9234111216131615, 0.8317603226204822, -0.47216746669929155]
- [-0.6575901921898251, 0.6898632745744093, -0.3130934557311871, -0.01912883144969446]
- [0.44357660868007465, 0.1578428896551969, -0.2716398846090342, 0.7702174784177053]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 70, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 290143582464564963}
  body: {segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 31.666666666666668, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 56.116612731677584, distance: 59.727555896338984, energy: 1444.3772658645607, generation: 103, seed: 290143582464564963}
