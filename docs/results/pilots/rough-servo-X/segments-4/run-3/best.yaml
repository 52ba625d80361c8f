format: creepture-genome/2
segments: 4
weights:
- [0, 0, -1, 0, 0, 1, 1, 1]
- [0, 1, 1, -1, -1, -1, 0, -1]
- [-1, 1, 0, 0, 1, 0, -1, -1]
- [1, 0, -1, 0, 0, 0, -1, 1]
- [1, 1, -1, 0, 1, 0, 0, 1]
- [0, 1, 0, 0, 0, 1, 1, -1]
- [0, 0, 1, 0, -1, 0, 0, 0]
- [0, 0, -1, -1, -1, 1, 1, 1]
initial_state:
- [-0.351, 0.6058291399352198, -0.565, 0.9033752202296018]
- [0.36765691767171993, 0.8378815823012692, 0.046, 0.585]
- [0.267, 0.893, 0.7599243984754962, 0.6286566275238681]
- [0.263, 0.591, 0.513, 0.15244951534728401]
- [0.635, 0.747, -0.4636752149492057, -0.6325293092711614]
- [-0.07782819195439758, 0.402, -0.9112124683473879, -0.0895587482445575]
- [0.139, 0.2844413231853366, 0.17328226631083216, 0.9088537654249771]
- [-0.181, 0.7557462167905452, 0.945, 0.046]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 1118103096167917567}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 77.53546279233697, distance: 89.59603500366211, energy: 5420.377274634919, generation: 60, seed: 1118103096167917567}
