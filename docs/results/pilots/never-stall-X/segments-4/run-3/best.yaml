format: creepture-genome/2
segments: 4
weights:
- [1, 1, -1, 0, -1, 0, 0, 0]
- [-1, 1, 1, 0, -1, 1, 1, 1]
- [0, -1, 1, 1, -1, -1, -1, -1]
- [0, -1, 1, 0, 1, -1, -1, 1]
- [0, 1, -1, 0, -1, 1, 0, 1]
- [0, 1, 0, 0, -1, 1, 1, 1]
- [-1, 0, 1, 0, -1, 0, 0, -1]
- [-1, 0, 0, -1, -1, 1, 0, 1]
initial_state:
- [-0.7674373155281154, 0.45461758640934213, -0.16429359834719554, -0.5748655965886477]
- [-0.029, 0.5364474228028008, -0.783, 0.4683440458860483]
- [-0.6612121203998409, -0.7496072481185957, -0.838, -0.031144375446181455]
- [-0.6554101138955543, 0.9320331232014852, -0.6421767621012484, 0.27122467944927486]
- [0.08652465362650544, 0.51, 0.274, -0.779121471462461]
- [0.3847637784390039, 0.18601622361072, -0.845, 0.666]
- [-0.039596567319224174, -0.891902277661227, 0.05509018664759341, 0.25558368187193026]
- [-0.17403537319835724, -0.012999664599165257, 0.9715477405706127, 0.8273858363067783]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 1118103096167917567}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 383.7129881627071, distance: 422.9455146789551, energy: 11114.59707042777, generation: 132, seed: 1118103096167917567}
