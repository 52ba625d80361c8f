format: creepture-genome/1
segments: 3
weights:
- [-1, 0, 0, 0, 0, -1]
- [0, 1, 0, 1, 0, -1]
- [-1, -1, -1, 1, 1, -1]
- [0, 0, -1, 0, 1, 1]
- [1, 1, -1, -1, 1, 1]
- [0, -1, 0, 1, 1, -1]
initial_state:
- [-0.8487251840062875, -0.6353886437648697, -0.7703159563131026, -0.3009736787705558]
- [0.17857055910974803, -0.9261375193820232, -0.8583789555096974, -1.0]
- [0.03155347067262548, 0.44551664509472405, -0.028120152350112157, -0.6385549093452689]
- [-0.9797954384402282, 0.09073626983971636, 0.7678319553136881, 0.36146891376069695]
- [-0.8572771699142034, -0.8477322103010634, 0.4925468500628272, 0.24417620416941863]
- [-0.19723570767792142, 0.2814157059781251, 0.18776931918612091, 0.5781337470310511]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 1.0}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 3256900100695934074}
  body: {segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 56.15654814574199, distance: 58.525110458277794, energy: 1421.1373875214813, generation: 121, seed: 3256900100695934074}
