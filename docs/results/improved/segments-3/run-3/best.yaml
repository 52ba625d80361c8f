format: creepture-genome/1
segments: 3
weights:
- [-1, -1, 1, 0, 0, -1]
- [0, 0, 1, 1, -1, -1]
- [0, -1, -1, 0, -1, 1]
- [1, 0, 0, 0, 1, 1]
- [1, 1, -1, -1, -1, 0]
- [1, -1, 1, 1, 1, 1]
initial_state:
- [-0.813302209669782, -0.4668524152068474, 0.9608846601661821, -0.006553928441587822]
- [-0.07086799554867913, 0.9119482301300426, -0.9821220091678641, 0.2071030836653447]
- [-0.9392544923769429, 0.5123907821481317, 0.21458226416706774, 0.02142266969996314]
- [0.4325677558239763, -0.022294802688168414, 0.44520117981026786, -0.9843931467137887]
- [-0.7644927422942, -0.5262779588927297, -0.07920190059231758, -0.5750409417080767]
- [0.09703011893696781, -0.6014817486293844, -0.6249063369694489, 0.9433684441735697]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 5940847508894668278}
  body: {segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 150.44876329358001, distance: 157.4107661650751, energy: 4177.201722897048, generation: 150, seed: 5940847508894668278}
