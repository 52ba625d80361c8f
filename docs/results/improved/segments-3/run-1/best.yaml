format: creepture-genome/1
segments: 3
weights:
- [-1, -1, 0, -1, 0, -1]
- [0, -1, 1, -1, -1, 0]
- [-1, -1, 1, 0, 0, 1]
- [-1, -1, -1, -1, 0, 1]
- [1, 0, -1, -1, 0, -1]
- [-1, -1, 0, 1, 1, 0]
initial_state:
- [-0.5307848768095591, -0.3428667993698351, -0.8462555892502903, -0.36577019616629114]
- [-0.7853843556465359, 0.728171849507892, -0.8438861012548371, -0.17367572196747738]
- [0.17764702180583888, 0.316480421257589, 0.6968861247781111, 0.08728089205633709]
- [0.09914509338215365, -0.23345812857598514, -0.7086732882832988, 0.2583965558842411]
- [-0.757177073813171, 0.913334071739824, 0.5173345417324611, 0.17582655253804505]
- [0.17063036635603895, 0.9975573354802538, -0.8766890028982748, -0.6023527261962875]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 3256900100695934074}
  body: {segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 139.00456138625464, distance: 145.84854428924322, energy: 4106.389741793148, generation: 101, seed: 3256900100695934074}
