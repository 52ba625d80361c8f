format: creepture-genome/2
segments: 6
weights:
- [-1, 1, -1, 0, 0, -1, -1, 0, -1, 1, -1, 1]
- [-1, -1, -1, 1, -1, 0, 0, 1, 1, 0, 0, 0]
- [1, 0, 1, 0, 1, 0, 0, -1, 0, -1, 1, -1]
- [1, 1, -1, 1, -1, 0, 0, 0, -1, -1, -1, 1]
- [0, 1, -1, 0, -1, 1, 0, 1, -1, -1, 0, -1]
- [0, 0, 1, 1, 0, -1, 1, 0, -1, 0, 1, -1]
- [1, -1, 0, 1, 0, -1, -1, 0, 0, 0, -1, 0]
- [0, -1, 0, -1, -1, -1, 1, -1, 1, -1, -1, 0]
- [0, 0, 1, 0, -1, -1, -1, 0, 1, -1, 1, 1]
- [0, -1, 1, 0, 1, 1, -1, 1, -1, 0, -1, 0]
- [1, 1, 0, 0, 1, 0, 0, 1, -1, -1, 0, 1]
- [0, -1, 0, 0, 1, 1, 0, 0, 0, 1, 1, 1]
initial_state:
- [0.973, -0.248, 0.389, -0.759]
- [0.63, 0.218, -0.057, 0.428]
- [-0.728, -0.895, -0.785, -0.24]
- [-0.71, 0.742, 0.547, 0.444]
- [-0.9009, 0.67, -0.514, 0.211]
- [0.202, -0.036, -0.616, -0.9]
- [-0.473, -0.019, 0.244, 0.704]
- [0.067, 0.076, 0.87219, 0.383]
- [-0.243, 0.852, -0.416, -0.021]
- [-0.956, 0.867, -0.7761600000000001, 0.723]
- [-0.874, -0.362, -0.592, -0.969]
- [0.825, 0.674, 0.737, -0.087]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3954735775278399938}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 64.9930801463716, distance: 80.046142578125, energy: 7991.81592532041, generation: 49, seed: 3954735775278399938}
