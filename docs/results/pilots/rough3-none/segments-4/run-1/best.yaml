format: creepture-genome/2
segments: 4
weights:
- [1, -1, 0, -1, 0, 0, 0, 1]
- [0, 0, 0, 1, 0, -1, 1, 0]
- [-1, 1, 0, 1, 0, 0, -1, 0]
- [0, 0, 0, -1, 0, -1, -1, 0]
- [1, -1, -1, 0, 1, 1, 0, 1]
- [0, 1, -1, -1, 0, 0, 1, 1]
- [1, 1, 1, 0, -1, 0, -1, 0]
- [0, 1, 0, -1, 0, 1, 1, 1]
initial_state:
- [-0.312, 0.6797300000000001, 0.74646, 0.517]
- [-0.171, 0.057, 0.028, 0.416]
- [-0.8517834999999999, -0.5600349, 0.5858, 0.128]
- [0.713, 0.59893, -0.276, -0.74]
- [0.613, 0.464, 0.564, 0.985]
- [0.791, -0.102, -0.052, 0.829]
- [-0.296, -0.8, 0.86328, -0.762]
- [0.0, 0.087, 0.241, -0.662]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 8922514844421172322}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 1903929458, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 81.83747263709245, distance: 93.92352676391602, energy: 5575.523496145551, generation: 52, seed: 8922514844421172322}
