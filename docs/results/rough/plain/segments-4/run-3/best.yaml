format: creepture-genome/2
segments: 4
weights:
- [0, 0, 0, 1, 1, 0, -1, 1]
- [0, -1, 1, 1, 0, -1, 0, 0]
- [1, 1, -1, -1, 0, -1, -1, -1]
- [-1, 1, -1, 0, 0, 1, -1, 0]
- [1, 1, -1, -1, 0, 0, 0, 0]
- [-1, -1, -1, 1, -1, 0, 1, 0]
- [0, -1, 1, -1, -1, -1, -1, 0]
- [-1, -1, 0, -1, -1, 1, 0, 0]
initial_state:
- [0.835, 0.326, -0.828, 0.922]
- [0.315, 0.423, -0.624, -0.135]
- [0.892, -0.666, -0.249, 0.055]
- [0.227, 0.591, 0.494, 0.19493]
- [-0.49797, -0.15, -0.433, -0.674]
- [-0.69, 0.091, 0.677, -0.1]
- [-0.792, -0.338, -0.868, -0.281]
- [-0.25, -0.664, -0.608, -0.104]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 1118103096167917567}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 57.4335942100859, distance: 74.37103652954102, energy: 5511.448750789895, generation: 59, seed: 1118103096167917567}
