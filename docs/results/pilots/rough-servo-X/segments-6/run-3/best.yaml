format: creepture-genome/2
segments: 6
weights:
- [0, 0, -1, 1, -1, 0, -1, -1, 1, 1, 1, 1]
- [-1, 1, 1, 1, -1, 0, 1, -1, 0, 1, -1, 0]
- [1, 0, -1, 0, 0, 0, 1, 0, 1, 0, -1, 0]
- [1, 1, -1, 1, 0, 0, -1, -1, 1, 0, 1, 1]
- [-1, 0, -1, 0, 0, 1, 1, 1, 0, 1, 1, -1]
- [0, 0, 1, -1, 0, -1, 0, 0, 0, 1, 1, 1]
- [-1, -1, -1, 0, -1, 1, -1, -1, 0, -1, -1, -1]
- [-1, 1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1]
- [1, 0, 0, 0, 0, -1, -1, 0, -1, -1, 1, 1]
- [1, 1, -1, 0, 0, 1, 0, 1, -1, -1, 1, 0]
- [-1, 1, 0, 1, 1, 1, 1, 1, -1, -1, -1, -1]
- [0, -1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0]
initial_state:
- [0.902, -0.926, 0.379, -0.003]
- [0.397, -0.998, -0.076, 0.8574240234330265]
- [0.215, 0.257, 0.4430836929676852, -0.399]
- [-0.6863309631552024, 0.839, -0.22, -0.57]
- [-0.5697408714951014, 0.6398096149670515, 0.843, 0.327]
- [0.891, -0.021676622644181312, -0.4595756846369709, -0.01]
- [-0.5611809737374659, 0.482, -0.704, -0.241]
- [0.225, 0.176, 0.952, -0.584]
- [-0.338, -0.286, 0.12338716858295631, -0.27616083303904915]
- [-0.202, -0.36, 0.312, 0.2112403924908547]
- [0.0104449522585296, 0.21211975052710014, 1.0, -0.9670477649480322]
- [0.825, -0.206, -0.1, 0.12633459311538453]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 3954735775278399938}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 52.453444730775146, distance: 67.42240142822266, energy: 8271.89744232094, generation: 56, seed: 3954735775278399938}
