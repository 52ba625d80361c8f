format: creepture-genome/1
segments: 3
weights:
- [1, -1, -1, -1, -1, 0]
- [0, 1, 1, 0, 1, -1]
- [1, 0, -1, 0, 0, 1]
- [1, -1, -1, 1, 0, 1]
- [0, -1, -1, -1, 1, -1]
- [1, -1, 0, 1, 0, 0]
initial_state:
- [-0.6912397288602281, -0.8978735720673552, -0.6760278476517179, 0.9110367971486434]
- [0.8159779182823246, -0.8013833483107293, -0.3682188411004115, -0.1705727883543655]
- [0.5605578215509323, -0.04261406769015911, -0.480430939377965, 0.16212444620160013]
- [0.08469468354616037, 0.6729064938479357, 0.7613881316890825, -0.06199019513329351]
- [0.31082539205163345, 0.36054470307957764, 0.4324315553084195, 0.9342877117295814]
- [0.20707890493379602, -0.7533108649605338, -0.6960181309858954, 0.5239489359817129]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 70, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 5940847508894668278}
  body: {segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 31.666666666666668, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 54.54153440694616, distance: 58.0421764778918, energy: 2100.385242567382, generation: 150, seed: 5940847508894668278}
