format: creepture-genome/1
segments: 3
weights:
- [-1, 0, -1, 1, 0, 0]
- [1, 0, 1, 0, 1, 0]
- [1, 0, -1, 1, -1, 1]
- [0, 1, 0, 1, 1, 1]
- [0, 0, -1, -1, 0, 1]
- [1, -1, 0, 0, 0, -1]
initial_state:
- [0.18877038157377757, -0.8847232070071471, 0.6688107662190197, -0.6711383291890232]
- [-0.9708671781437826, -0.5168798191939963, -0.31210641866628475, -0.34719833437119685]
- [-0.9507462639154318, 0.7006362749453539, -0.9236514480023386, 0.2754335956313463]
- [1.0, -0.4255073068287864, -0.15748093907918226, -0.7463741334617475]
- [0.6556871081998141, 0.03119732432325617, -0.9206039812030775, -0.7234152860417701]
- [0.20856511806178957, 0.8101712869504832, -0.6454192992609129, 0.6460168956904799]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 70, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 1146155497846456982}
  body: {segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 31.666666666666668, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 55.641064639944844, distance: 59.23569130514235, energy: 2156.775999118505, generation: 114, seed: 1146155497846456982}
