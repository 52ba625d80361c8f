format: creepture-genome/1
segments: 3
weights:
- [-1, 1, -1, -1, 1, -1]
- [-1, 0, 0, 0, -1, -1]
- [0, -1, -1, 1, -1, 1]
- [1, -1, 0, 1, 0, 0]
- [1, 0, 0, -1, 1, -1]
- [0, -1, 0, 1, 1, 0]
initial_state:
- [-0.04236275945015919, 0.5651674281334105, -0.8915282323044496, 0.395992044456713]
- [-0.1788265831069058, 0.6942092056586656, 0.9761933675337493, -0.8907234133466256]
- [0.8745593479238802, -0.18322499311209173, 0.9554089057841758, -0.5253599369508446]
- [-0.26296982110074796, 0.9938973559862849, 0.4106676798394244, -0.10098249197250286]
- [-0.21129092339722444, 0.8249808520711259, -0.710855664097631, 0.22304030848994127]
- [0.7151797287152769, -0.8176279250100636, -1.0, -0.18964636207737906]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 1146155497846456982}
  body: {segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 148.07761891505635, distance: 155.18618573171312, energy: 4265.140089994066, generation: 140, seed: 1146155497846456982}
