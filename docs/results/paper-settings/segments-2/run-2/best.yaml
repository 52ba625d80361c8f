format: creepture-genome/1
segments: 2
weights:
- [0, 1, -1, 1]
- [0, 0, 1, 1]
- [0, -1, -1, -1]
- [1, 1, 1, 1]
initial_state:
- [-0.6749447848686382, -0.6470914699507393, 0.32200772372188724, 0.1704537919637923]
- [0.07137241024945552, -0.032173247927797854, 0.4977879243723936, 0.3223531245025266]
- [-0.7362464186064224, 0.2687888981575477, -0.1975763380890201, -0.41380738512168014]
- [0.5764839669414519, 0.716748793735786, -0.8258443684045684, -0.18331655070715894]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 1.0}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 8218537851032194538}
  body: {segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 45.047640839003606, distance: 47.44172180268623, energy: 957.6323854730517, generation: 125, seed: 8218537851032194538}
