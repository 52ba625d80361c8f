format: creepture-genome/1
segments: 2
weights:
- [-1, 1, -1, 1]
- [-1, 1, 1, 1]
- [0, -1, 0, 0]
- [-1, 1, 0, -1]
initial_state:
- [0.6410257532552652, 0.7027877756109131, -0.10883572664467311, 0.1992005488846289]
- [-0.5358206116725246, 0.844380069413098, -0.4330369228713673, -0.6448525678154191]
- [0.8568578719012081, 0.05916426324906102, -0.2646194371007775, -0.6670546911284678]
- [-0.38638312046143564, 0.8330460466318652, -0.8473397538892644, 0.13842881422478573]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 1.0}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 290143582464564963}
  body: {segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 39.92210046032276, distance: 42.24988024071386, energy: 931.1119121564384, generation: 145, seed: 290143582464564963}
