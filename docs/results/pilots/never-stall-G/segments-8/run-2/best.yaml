format: creepture-genome/2
segments: 8
weights:
- [-1, 0, -1, 0, -1, 0, 0, 1, -1, 0, -1, -1, 1, 1, -1, 0]
- [1, 0, 0, 1, -1, 0, 1, -1, -1, -1, 0, 0, 0, -1, 0, 1]
- [0, 0, 0, 0, 0, -1, 1, 0, -1, -1, 1, 1, -1, -1, 1, 0]
- [-1, 1, -1, -1, 0, 1, -1, 0, 1, -1, -1, 0, 1, -1, -1, 0]
- [0, -1, -1, 0, 1, 0, 1, 0, 1, 0, 0, -1, 0, 0, 0, 0]
- [-1, 0, 0, 1, 1, 1, 0, 1, -1, 1, 1, 0, 0, 1, 0, 1]
- [1, 1, 0, -1, -1, 0, -1, 1, 1, 1, -1, -1, -1, -1, 0, 0]
- [1, 0, -1, -1, -1, 1, 0, 1, 0, 0, -1, 0, -1, -1, 1, 0]
- [-1, -1, 0, 0, -1, -1, -1, 1, -1, 1, -1, -1, -1, 1, 0, -1]
- [0, 0, -1, -1, -1, 0, -1, 1, 0, 0, 1, 0, -1, 0, 1, 1]
- [1, 0, 0, 0, 1, -1, -1, -1, -1, -1, 1, 1, 1, 0, 1, -1]
- [1, 1, 0, 0, 1, -1, 1, 0, 0, 0, 1, 0, 1, 1, -1, -1]
- [1, 0, 1, -1, 1, 0, 1, 0, 1, 0, -1, -1, 0, 0, -1, 1]
- [0, 1, 1, 0, -1, 1, 0, 1, 1, 0, 1, -1, -1, 0, 1, 0]
- [1, -1, 0, 1, -1, -1, 0, -1, 0, 0, -1, 0, -1, 0, 1, -1]
- [-1, 1, 1, 0, -1, 1, 1, 0, 1, -1, 0, 0, 0, 1, 1, 0]
initial_state:
- [-0.867, 0.329, -0.489, -0.338]
- [0.836, 0.158, -0.1881, -0.758]
- [-0.098, -0.184, -0.386, 0.453]
- [0.358, -0.49288, -0.279, -0.689]
- [0.046, 0.656, -0.03, -0.608]
- [0.42372, -0.248, 0.866, 0.444]
- [0.1, -0.461, 0.819, -0.397]
- [-0.672, -0.3465, 0.461, -0.118]
- [-0.6019599999999999, -0.28, -0.335, -0.386]
- [-0.097, 0.214, -0.041, 0.215]
- [-0.833, -0.742, -0.183, 0.5433800000000001]
- [0.10395, 0.488, -0.788, 0.433]
- [-0.875, 0.446, -0.294, -0.138]
- [0.45551, 0.226, -0.066, 0.803]
- [-0.083, -0.631, 0.26563000000000003, 0.702]
- [0.511, -0.618, 0.449, 0.783]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3709673357700601710}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 101.68968552991241, distance: 146.66937255859375, energy: 21481.545041897905, generation: 145, seed: 3709673357700601710}
