format: creepture-genome/1
segments: 2
weights:
- [1, 0, -1, 1]
- [0, -1, 1, 1]
- [-1, -1, 0, -1]
- [1, 1, 1, 0]
initial_state:
- [-0.3960057288449956, 0.569319848387549, -0.4006682330899283, -0.33224159584205304]
- [0.3992581384995384, 0.08815229738635155, 0.9174586955907744, -0.5427519288753095]
- [-0.21061579306757428, 0.15896125055206967, 0.6387294767954755, 0.2706454099313168]
- [-0.4511371198220944, -0.3061009344654681, -0.40673055018462534, -0.6274908701343989]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 8218537851032194538}
  body: {segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 126.64147615909434, distance: 133.82791479541643, energy: 2874.5754545288364, generation: 139, seed: 8218537851032194538}
