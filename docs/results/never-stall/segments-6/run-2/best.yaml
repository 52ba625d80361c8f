format: creepture-genome/2
segments: 6
weights:
- [-1, 1, 0, 0, -1, 0, 0, 0, 1, 1, 1, 0]
- [1, 0, 1, -1, -1, 1, 1, 1, -1, 0, 0, 0]
- [-1, -1, 0, -1, -1, -1, 1, 0, 0, -1, -1, 0]
- [-1, -1, -1, -1, -1, 0, -1, -1, 1, 0, -1, 1]
- [0, 0, 0, 0, 0, -1, -1, 0, -1, 1, 1, 0]
- [-1, 1, 0, 0, 0, -1, 1, 1, 0, -1, 1, 0]
- [0, 0, 1, 1, -1, 0, 1, 1, -1, -1, 0, 0]
- [1, 1, 1, 1, -1, -1, 0, -1, 1, -1, -1, 1]
- [1, -1, -1, -1, 1, -1, -1, -1, 0, 1, -1, 0]
- [-1, 1, 1, -1, 1, 1, -1, -1, 0, 1, 0, 1]
- [1, 1, 1, 1, 0, 1, 0, -1, -1, -1, 1, -1]
- [-1, 0, 1, -1, 1, -1, 0, -1, 0, 1, 1, -1]
initial_state:
- [0.089, -0.298, 0.181, -0.097]
- [0.846, 0.81103, 0.70397, 0.90496]
- [0.786, -0.06336, -0.723, 0.435]
- [0.28583, -0.90585, 0.646, 0.104]
- [-0.679, 0.494, -0.289, -0.47974999999999995]
- [-0.078, -0.3369663, 0.638, -0.813]
- [-0.583, -0.574, -0.684, 0.313]
- [0.7469253, 0.976, -0.004, 0.39402000000000004]
- [0.817, 0.944, -0.548, -0.687]
- [-0.045, -0.198, -0.71609, -0.261]
- [0.33051240000000004, -0.414, -0.642, 0.61974]
- [-0.994, 0.95243, 0.259, 0.85]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 594432078967048507}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 282.34721983237057, distance: 334.82701110839844, energy: 16442.292063852787, generation: 142, seed: 594432078967048507}
