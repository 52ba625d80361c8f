format: creepture-genome/1
segments: 2
weights:
- [-1, -1, -1, -1]
- [0, 1, 1, -1]
- [1, -1, 0, -1]
- [0, 1, -1, -1]
initial_state:
- [-0.2723826376685885, 0.9036113359685145, 0.378306968336793, 0.6139531969302556]
- [0.9417465141302246, -0.8224646005189946, 0.9932250461409141, 0.37230347912458595]
- [0.6097720663259936, 0.581995665422129, 0.2811970076830602, -0.8156576574350566]
- [-0.5261533572675888, 0.17728445262409914, -0.18329028482230791, -0.16453166995807186]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 70, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 8218537851032194538}
  body: {segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 31.666666666666668, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 58.98050974773653, distance: 62.68015230517358, energy: 1479.857022974822, generation: 99, seed: 8218537851032194538}
