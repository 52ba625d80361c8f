format: creepture-genome/2
segments: 6
weights:
- [1, -1, 0, 1, -1, 1, 1, 1, -1, -1, -1, -1]
- [1, -1, 0, 1, 1, 1, 0, -1, -1, -1, 0, 1]
- [0, 1, 1, 0, 0, 1, 1, -1, -1, 1, 0, 1]
- [1, -1, 1, -1, 0, 0, 0, 1, 0, 0, -1, 0]
- [0, 1, -1, 1, 1, 0, 0, -1, 1, 0, 1, 0]
- [1, -1, -1, 1, 0, -1, -1, 1, -1, 1, -1, 0]
- [0, -1, -1, -1, -1, -1, -1, 1, 0, 1, 0, -1]
- [-1, 1, 0, -1, -1, 0, 0, 1, 1, -1, -1, -1]
- [-1, -1, 0, 1, 0, -1, 0, 0, -1, 1, -1, 1]
- [-1, 0, 1, 1, -1, 1, 1, 0, -1, 0, 1, 1]
- [0, 1, 1, 0, -1, 1, 1, 0, -1, 0, -1, -1]
- [-1, 1, 1, 0, 1, 0, 1, 1, 1, -1, 1, -1]
initial_state:
- [-0.3086349474108394, -0.151, -0.7053956395321594, -0.709]
- [0.45627487128786265, -0.781, -0.471, -0.272]
- [0.438, -0.857, 0.543, 0.8090972604890297]
- [0.171, 0.01866301858597602, -0.055946643700208874, 0.517]
- [-0.951, 0.7758592520881461, -0.136, -0.336]
- [-0.257, -0.123, -0.129, 0.281]
- [0.36699502602709005, 0.401, -0.295, -0.7609345514557977]
- [0.23569788391143653, 0.006737454796259965, 0.1823270629175464, -0.310078457495795]
- [-0.8228671248809063, -0.9697456243694937, 0.3370511175952593, 0.725]
- [0.43863993022575587, -0.584, 0.9022142189655133, -0.069]
- [0.156, 0.7709669673844269, 0.12, -0.37059974294577]
- [-0.5708706529559846, -0.418, -0.012, 0.292]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 594432078967048507}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 56.55313725098621, distance: 65.029052734375, energy: 8243.656582875567, generation: 60, seed: 594432078967048507}
