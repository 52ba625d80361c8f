format: creepture-genome/1
segments: 2
weights:
- [1, 1, -1, 0]
- [-1, -1, 0, 1]
- [-1, -1, 1, -1]
- [1, 1, 1, 0]
initial_state:
- [-0.2092919958386537, -0.5420890679053672, -0.7910064161610505, -0.09027463046911632]
- [-0.015850206569272718, 0.9355429882114669, -0.6439348301619203, 0.47872825598262514]
- [-0.7389696469358233, 0.7425273970129205, -0.46464130541872434, 0.3080800711249584]
- [0.7618166565732248, -0.053469321479535425, 0.7781399065841963, 0.0025800170034903022]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 6381324052263925146}
  body: {segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 133.27086258184343, distance: 140.24348001610414, energy: 2789.046973704286, generation: 65, seed: 6381324052263925146}
