format: creepture-genome/2
segments: 2
weights:
- [-1, 1, -1, 1]
- [1, 0, 1, 1]
- [-1, -1, 1, -1]
- [1, 1, 1, -1]
initial_state:
- [-0.2682719010108108, 0.6399219841781033, 0.27892103910431715, 0.8391349962364958]
- [0.10205670931281093, 0.8905689615672392, 0.6860579370469242, 0.3813405295769785]
- [0.8837111092238535, 0.5501457006723371, -0.21560712336753704, 0.1947189111502935]
- [-0.873409390595397, 0.47489789927242587, 0.6305977155200855, -0.443466247121296]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 8218537851032194538}
  body: {engine: pymunk, segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 44.574316598573155, distance: 46.860390433851606, energy: 914.4295341113811, generation: 150, seed: 8218537851032194538}
