format: creepture-genome/2
segments: 4
weights:
- [0, 1, -1, 0, 0, 1, -1, 1]
- [0, -1, 0, 1, 1, 0, 0, 0]
- [1, -1, -1, 0, -1, -1, 1, 0]
- [-1, -1, 1, 1, -1, 0, 0, 1]
- [-1, 0, 0, 0, -1, 0, 0, -1]
- [-1, 0, 0, -1, 0, -1, 0, 0]
- [0, -1, 1, 1, 0, -1, 1, 1]
- [1, 0, -1, 1, 0, -1, 1, 1]
initial_state:
- [-0.442720422349808, 0.9826412410778733, -0.07560743055118024, -0.9180810459025257]
- [-0.537194486601902, -0.9713139392169234, -0.32318952170682946, -0.10613738778033932]
- [0.5148843381385075, 0.07124387046646441, -0.4656602959839539, -0.5386913703647616]
- [-0.61686371885289, 0.0653872694803254, -0.7502264131170032, -0.5928740872088709]
- [-0.8573724435418582, 0.8384785675063167, -0.506761448402543, -0.17123058332853014]
- [-0.29204013035326115, -0.24637865848867513, 0.26996515376392005, -0.6665567981483493]
- [-0.6746636808591442, -0.2635872009733675, 0.7225459535183498, 0.9199287258394073]
- [0.5495661995773728, 0.024072167235515307, -0.8114375794469588, -0.7250382274042264]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: contact_events, feedback_gain: 1.0,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 8922514844421172322}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 1.1427573626268113, distance: 9.971169963724584, energy: 5389.3201429031415, generation: 17, seed: 8922514844421172322}
