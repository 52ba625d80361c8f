format: creepture-genome/2
segments: 2
weights:
- [-1, 1, 0, 1]
- [0, -1, 1, 1]
- [0, -1, -1, 0]
- [0, 1, 1, 0]
initial_state:
- [0.6179054450123247, 0.091, 0.05750936875767147, -0.249]
- [0.329, 0.3232440142187556, -0.116, 0.567]
- [-0.3241141652089361, -0.6613385709789646, 0.988, 0.43538293528925165]
- [0.553, -0.9014264574019769, -0.33158043341630683, 0.671]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 6381324052263925146}
  body: {engine: box2d, segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 108.94970987262198, distance: 120.6787919998169, energy: 2824.1454422130078, generation: 53, seed: 6381324052263925146}
