format: creepture-genome/1
segments: 3
weights:
- [1, 0, 0, -1, 1, -1]
- [0, 0, 1, -1, -1, -1]
- [0, 0, 1, 1, 0, 1]
- [1, -1, 0, 1, 0, 0]
- [0, 0, -1, 0, -1, 0]
- [1, -1, 0, 1, 0, 0]
initial_state:
- [-0.2174826681287119, 0.11623404472961568, 0.3500304005462519, -0.7336110282281143]
- [0.29046794996682873, -0.04049455254668666, 0.4444661645343402, 0.5228778142007183]
- [0.1794118777211221, 0.9317341622085202, 0.49702049450221414, 0.6686358668503876]
- [0.8357397723456849, -0.38861853619314923, -0.676382786997001, -0.021871467762874422]
- [-0.9584298884080011, 0.5044686271953245, -0.16133058055723515, -0.8184288022373443]
- [-0.7036482835001157, 0.9331573872843683, 0.006460680171458242, 0.3792504879362138]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 1.0}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 5940847508894668278}
  body: {segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 58.517570315407646, distance: 60.9197249222339, energy: 1441.2927640957525, generation: 148, seed: 5940847508894668278}
