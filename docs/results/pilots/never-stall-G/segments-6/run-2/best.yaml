format: creepture-genome/2
segments: 6
weights:
- [0, -1, -1, 1, 1, 1, 0, 0, 1, 0, 1, 1]
- [1, -1, 1, 1, -1, 0, 0, 0, 0, 1, 0, 0]
- [0, 0, 0, 0, -1, -1, 0, 0, 0, 1, 1, 1]
- [1, -1, 0, 1, -1, 1, -1, 1, 0, -1, -1, -1]
- [-1, -1, -1, -1, 1, 1, -1, -1, -1, -1, -1, 0]
- [-1, 0, 0, -1, 0, 1, 0, 0, 1, 0, 0, 0]
- [-1, 0, 1, 0, -1, 1, 0, 1, 0, 1, 0, 1]
- [0, -1, 1, 0, 0, 0, 1, 0, 1, -1, -1, 1]
- [-1, 0, 0, 0, -1, -1, 1, -1, -1, -1, 1, 1]
- [1, 1, 1, 0, -1, -1, -1, 0, -1, 1, 0, -1]
- [0, 0, -1, 0, 0, -1, 0, 0, 0, -1, 1, 0]
- [1, 0, 1, 1, -1, 0, -1, -1, -1, 1, 0, -1]
initial_state:
- [-0.20503000000000002, 0.08484, -0.65439, 0.921597831]
- [0.14354999999999998, 0.898, 0.155, 0.214]
- [-0.292, 0.868, 0.512, 0.86]
- [-0.942, 0.301, -0.003, 0.915]
- [0.322, 0.03131, 0.681, 0.89]
- [0.75851, -0.652, 0.06534000000000001, -0.343]
- [0.835, 0.811, 0.7181099999999999, -0.124]
- [0.454, -0.688, 0.027, 0.359]
- [0.85, 0.83, 0.607, 0.038]
- [0.426, -0.775, -0.47, -0.823]
- [-0.149, 0.537, -0.36865, -0.343]
- [-0.52419, 0.75346, 0.498, -0.92862]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 594432078967048507}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 119.93516533769404, distance: 156.60423278808594, energy: 16164.513297364432, generation: 109, seed: 594432078967048507}
