format: creepture-genome/2
segments: 6
weights:
- [0, 0, 0, 1, 1, 1, 0, 1, 1, 0, 1, -1]
- [-1, 1, 1, 0, 0, 0, 1, 1, 1, 1, 1, 0]
- [0, 0, -1, 0, 0, -1, 1, -1, 1, -1, -1, 1]
- [0, -1, 1, -1, -1, -1, 0, -1, 0, 1, -1, 0]
- [0, 0, 1, 0, 1, -1, -1, -1, -1, -1, 1, 1]
- [1, 1, 0, 1, 1, 1, 0, 0, -1, 0, 0, -1]
- [0, 1, 1, 0, 0, 1, 0, 0, -1, 1, 0, -1]
- [-1, -1, 0, 1, 0, 1, -1, -1, -1, 1, 1, -1]
- [1, 1, -1, 0, 1, 0, -1, -1, 0, -1, 1, 1]
- [-1, 0, 0, 0, 1, -1, 1, -1, -1, 1, -1, 0]
- [-1, -1, 1, 1, -1, 1, 0, 0, -1, -1, -1, 0]
- [0, -1, -1, 0, 0, 1, 1, 0, -1, 0, 0, 1]
initial_state:
- [0.166, -0.555, 0.444, 0.915]
- [0.465, -0.961, 0.254, -0.187]
- [0.522, 0.95, 0.678, 0.654]
- [-0.305, -0.144, -0.47, -0.054]
- [0.016, -0.147, 0.354, -0.765]
- [0.659, -0.064, 0.459, 0.017]
- [0.593, 0.962, 0.609, -0.467]
- [-0.646, -0.898, 0.432, -0.049]
- [0.871, 0.426, 0.123, 0.431]
- [-0.98576, 0.65835, 0.293, 0.292]
- [0.20295, 0.835, -0.503, -0.497]
- [-0.508, -0.688, 0.943, -0.148]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3954735775278399938}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 2.6802770156739895, distance: 13.212898254394531, energy: 7114.843832359753, generation: 28, seed: 3954735775278399938}
