format: creepture-genome/2
segments: 4
weights:
- [0, -1, 0, 0, -1, 1, -1, 1]
- [0, 0, -1, 1, 0, 0, 0, -1]
- [1, 1, 0, 1, 1, -1, -1, -1]
- [1, 1, -1, 0, 0, 0, -1, -1]
- [0, -1, -1, 1, 0, 1, -1, 0]
- [-1, -1, 0, -1, -1, 0, 0, 0]
- [-1, 1, 1, 0, 0, -1, 0, 0]
- [-1, -1, -1, 0, -1, 1, 0, 0]
initial_state:
- [-0.985, -0.646, -0.171, -0.986]
- [0.448, 0.785, -0.018, -0.90981]
- [-0.802, 0.563, 0.08, -0.998]
- [-0.483, 0.528, 0.468, -0.787]
- [0.53361, 0.204, -0.26664, 0.013]
- [-0.336, -0.959, 0.871, 0.723]
- [0.533, -0.237, 0.345, 0.25]
- [-0.852, -0.241, 0.94248, 0.344]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3,
    feedback_gains: evolved_from_zero, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 4868251178854234535}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 77.52237487373931, distance: 99.84978103637695, energy: 5659.667018766006, generation: 55, seed: 4868251178854234535}
