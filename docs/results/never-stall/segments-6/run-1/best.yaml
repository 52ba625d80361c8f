format: creepture-genome/2
segments: 6
weights:
- [1, 0, -1, 1, 0, 0, 1, 0, 0, 1, 0, 0]
- [0, 0, 1, 1, -1, 1, -1, 0, -1, -1, 1, 1]
- [1, 0, 1, 1, 1, -1, 0, 1, 1, -1, -1, -1]
- [1, -1, -1, 0, 0, -1, 0, 1, 0, -1, 1, 1]
- [1, 1, 1, -1, 1, 1, -1, 0, 1, 0, -1, 1]
- [-1, 1, 1, 0, -1, 1, 1, 0, 0, 1, 1, 1]
- [0, 0, 1, 0, -1, -1, 1, 0, 0, -1, -1, -1]
- [0, 0, -1, 0, 1, -1, -1, -1, 1, 0, -1, -1]
- [1, 1, -1, 1, 1, 0, 0, 0, 1, 1, 0, 1]
- [-1, 0, -1, 0, 1, -1, 0, -1, -1, 1, 1, 0]
- [-1, 0, 1, -1, -1, 0, 0, 0, -1, -1, 0, 0]
- [1, 0, -1, 1, -1, 1, 1, -1, -1, 0, 0, -1]
initial_state:
- [0.542, -0.57519, 0.748, -0.776]
- [-0.25654, -0.225, 0.732, 0.719]
- [0.46431, -0.487, 0.169, 0.457]
- [0.193, -0.55954, -0.928, -0.326]
- [-0.223, 0.561, 0.844, -0.522]
- [-0.791, -0.04, -0.471, -0.387]
- [-0.915, 0.439, -0.838, 0.452]
- [-0.874, -0.621, -0.972, 0.422]
- [0.185, 0.533, -0.44, 0.238]
- [-0.213, -0.009, -0.4848, -0.385]
- [-0.2626, -0.431, 0.491, -0.75649]
- [0.466, 0.068, 0.098, -0.989]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3831481070695059561}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 338.20602856489126, distance: 389.06044006347656, energy: 16434.45418250758, generation: 148, seed: 3831481070695059561}
