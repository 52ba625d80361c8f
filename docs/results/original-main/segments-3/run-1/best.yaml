format: creepture-genome/1
segments: 3
weights:
- [1, 1, 1, -1, 1, 1]
- [1, 0, 1, 0, -1, 1]
- [0, 0, 1, 0, 1, 1]
- [0, 0, 1, 1, 1, -1]
- [1, 0, -1, -1, -1, 0]
- [0, 1, 0, 1, 1, 0]
initial_state:
- [0.7893501033887541, -0.6624024363837291, -0.8979561567674506, 0.6907667312403014]
- [0.33623583471705004, -0.9858013195958644, 0.27055996046755465, 0.9544638912323575]
- [0.7266566449650618, 0.8722431412523051, 0.15434631454353864, -0.11644318926121833]
- [-0.9381304589688704, 0.6825672246996106, 0.17154150112601377, -0.3521472572872113]
- [0.5580910625307567, -0.5742496936236059, -0.9098563561593808, 0.8446444034904574]
- [0.11693318369772387, 0.6742859783667458, -0.7078581079254456, 0.0870862942252868]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 70, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 3256900100695934074}
  body: {segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 31.666666666666668, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 54.86625651689331, distance: 58.39464547661569, energy: 2117.0333758334305, generation: 142, seed: 3256900100695934074}
