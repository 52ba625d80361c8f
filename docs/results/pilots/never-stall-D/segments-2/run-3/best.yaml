format: creepture-genome/2
segments: 2
weights:
- [0, -1, 0, 1]
- [1, 0, 1, 1]
- [-1, 1, -1, -1]
- [1, 1, 1, -1]
initial_state:
- [0.39016994132683214, 0.4628551597798738, 0.9716276047379699, -0.9461303823365064]
- [0.9824706477962885, 0.38451630310083584, -0.19843575835105592, 0.46521009942873104]
- [-0.7349588150719609, -0.08532021109423082, -0.7155125945552617, 0.7480217348857521]
- [0.061067803316843354, -0.1590148424769466, 0.49423872622562487, 0.15359142593297787]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: joint_position, feedback_gain: 1.0,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 6381324052263925146}
  body: {engine: pymunk, segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 44.020965490581574, distance: 60.357772346989165, energy: 4757.349365976901, generation: 109, seed: 6381324052263925146}
