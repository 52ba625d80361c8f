format: creepture-genome/1
segments: 2
weights:
- [1, 1, -1, 1]
- [-1, 1, 0, 1]
- [-1, -1, 0, -1]
- [1, 1, 1, 0]
initial_state:
- [-0.8903549510626733, 0.11582057951524165, 0.24832778619145854, -0.42325540890386987]
- [0.8269404001060914, 0.266288983697646, -0.3729116360217776, -0.6744673515784905]
- [0.6569921947430711, -0.05066387971930103, 0.043208665660849105, 0.7609305910344704]
- [0.8878365955485288, 0.25503621991849124, 0.7922609260809416, -0.6604427705499458]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 1.0}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 6381324052263925146}
  body: {segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 46.52505138035597, distance: 49.069683418174975, energy: 1017.8528151276032, generation: 109, seed: 6381324052263925146}
