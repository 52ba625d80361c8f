format: creepture-genome/2
segments: 4
weights:
- [0, -1, 0, -1, -1, 0, 1, 1]
- [1, 0, -1, 0, -1, -1, -1, 0]
- [0, 0, -1, 0, 1, -1, 0, -1]
- [1, -1, 0, -1, 1, -1, -1, 0]
- [1, 0, 0, 1, 0, 1, 1, 1]
- [1, -1, -1, 0, -1, -1, 1, 1]
- [-1, 0, 0, 0, -1, -1, -1, 0]
- [1, -1, -1, -1, -1, 1, 1, 1]
initial_state:
- [0.567, -0.48, -0.57, 0.119]
- [0.21, -0.088, -0.779, 0.299]
- [0.094, -0.288, 0.76527, 0.632]
- [0.328, -0.15, -0.861, 0.383]
- [-0.08, 0.818, -0.05445, 0.236]
- [-0.372, -0.445, 0.569, -0.956]
- [-0.294, -0.254, -0.698, -0.966]
- [0.908, -0.581, 0.089, -0.92664]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 7160645893321386302}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 66.22823132626488, distance: 84.24621200561523, energy: 5552.285910963687, generation: 48, seed: 7160645893321386302}
