format: creepture-genome/2
segments: 4
weights:
- [0, -1, -1, 0, 0, 1, 0, 0]
- [-1, 0, -1, 0, 1, -1, 0, -1]
- [0, -1, 0, 1, -1, 0, -1, -1]
- [1, 0, 0, 0, -1, 1, 0, 0]
- [-1, 0, -1, -1, 0, 1, -1, -1]
- [-1, 0, 1, 0, 0, 0, 0, 1]
- [0, 1, 1, 0, -1, -1, 0, -1]
- [0, 0, -1, -1, -1, -1, 1, 0]
initial_state:
- [0.673, -0.355, -0.543, 0.229]
- [-0.411, 0.224, -0.461, -0.612]
- [0.797, -0.684, -0.46728, -0.6666000000000001]
- [-0.857, -0.288, 0.527, 0.442]
- [0.78679, -0.436, 0.198, 0.444]
- [0.116, 0.519, 0.66, 0.057]
- [-0.285, 0.421, 0.449, -0.449]
- [-0.54, 0.087, -0.637, -0.052]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3,
    feedback_gains: evolved_from_zero, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 8922514844421172322}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 48.30244808975347, distance: 66.79372787475586, energy: 5345.584887351863, generation: 55, seed: 8922514844421172322}
