format: creepture-genome/2
segments: 2
weights:
- [-1, 1, 0, 1]
- [1, 1, 1, 1]
- [-1, -1, 1, -1]
- [1, 1, 1, 0]
initial_state:
- [0.9554814673850243, 0.4713209590791219, 0.25234809384118595, 0.17347368027905974]
- [-0.7278772729292324, 0.5601459928980373, -0.37928906538237905, -0.6716170836363897]
- [0.4434327093183845, 0.42083709073991815, -0.6267089277000969, 0.6752619405742358]
- [-0.22345251306291464, 0.3436650032075104, -0.48944631177686726, 0.13436657579653177]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 6381324052263925146}
  body: {engine: box2d, segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0}
result: {fitness: 53.01168215004893, distance: 55.40762805938721, energy: 958.378363735311, generation: 133, seed: 6381324052263925146}
