format: creepture-genome/1
segments: 2
weights:
- [1, 1, 0, 0]
- [1, 1, 1, 0]
- [-1, -1, 1, 0]
- [-1, 1, 0, 0]
initial_state:
- [-0.21393805464886206, 0.663626271972184, -0.8222307295209452, -0.44244456290966117]
- [0.9162587199325758, -0.8395556757181319, 0.767576304674997, -0.7323347291230518]
- [-0.5812690998342444, 0.006584204581607578, 0.9809182833193277, 0.7049371878591528]
- [0.5220963091282433, 0.3943601958479207, 0.5066469291874149, -0.08787381815205857]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 70, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 6381324052263925146}
  body: {segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 31.666666666666668, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 57.23226613965352, distance: 60.78957572753687, energy: 1422.9238351533418, generation: 120, seed: 6381324052263925146}
