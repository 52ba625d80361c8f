format: creepture-genome/2
segments: 6
weights:
- [1, -1, 0, 0, 0, 0, 1, -1, -1, 0, 1, -1]
- [-1, -1, 1, 1, -1, 1, -1, 0, -1, -1, 1, -1]
- [1, 0, 1, -1, 1, 1, 0, 0, 1, 0, -1, 1]
- [1, 1, 0, 0, 1, -1, 0, 1, 1, 1, -1, 0]
- [1, 1, 0, -1, 1, 0, 0, 1, 1, 1, 0, 1]
- [-1, 1, 0, -1, 0, -1, 0, 1, 0, -1, 0, 0]
- [-1, 1, 0, -1, 0, -1, 0, 0, 0, 1, -1, -1]
- [0, 0, 1, -1, -1, 0, 1, -1, 0, 1, -1, 0]
- [1, -1, 0, 1, -1, -1, -1, -1, 0, 0, 0, 0]
- [-1, 1, 1, -1, 0, 1, -1, -1, 0, 1, 1, 1]
- [0, 0, 0, 0, 0, 1, 0, 1, -1, 1, 0, -1]
- [1, 0, 1, 0, 0, 0, 0, 0, -1, 1, 1, 1]
initial_state:
- [0.441, -0.298, -0.5883991799120062, -0.6629993530882689]
- [-0.74, -0.969, -0.9531386510263369, -0.6611120013988133]
- [0.829, -0.9395356706712915, -0.357, 0.156]
- [0.443, -0.3415572488682117, 0.661, 0.3475906672191419]
- [-0.7851699226927769, 0.19892978901657743, 0.6719956964808907, -0.606]
- [-0.563, -0.315, 0.533, 0.628]
- [0.379, -0.562, -0.684, 0.67]
- [0.623, 0.896, 0.713, -0.437]
- [0.09, -0.273, -0.42830104235671407, 0.261]
- [1.0, -0.198, 0.868, 0.03305886151764237]
- [-0.205, -0.188, -0.21346042414014155, -0.776]
- [-0.469, 0.708, -0.07403500784868808, -0.8853850148606777]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 594432078967048507}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 64.8388084593548, distance: 79.37435913085938, energy: 8225.616484077262, generation: 47, seed: 594432078967048507}
