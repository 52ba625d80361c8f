format: creepture-genome/2
segments: 3
weights:
- [-1, 1, -1, -1, 0, 0]
- [0, 1, 0, -1, -1, -1]
- [-1, -1, 1, 1, -1, 0]
- [1, -1, 1, 0, 0, 0]
- [1, 0, 0, 1, -1, 0]
- [-1, -1, -1, 1, 1, 1]
initial_state:
- [0.7929323752993546, 0.2792118053300859, 0.13684677516702504, -0.6907078426260571]
- [0.2827423759049603, -0.11388375800166452, -0.6931116251076193, 0.3966877380139126]
- [0.8289963356567207, -0.7973515099359205, -0.1658584235012615, -0.414026798326495]
- [0.1745594955532086, -0.5724687722355138, 0.27361661241790136, -0.45900790057715424]
- [0.7741047796711398, 0.5034042697835144, -0.13143661633552642, 0.0854445868049591]
- [-0.26357886297862715, -0.8549793493033777, -0.9400157059586534, -0.4152030255034475]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 3256900100695934074}
  body: {engine: pymunk, segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 47.96039170733002, distance: 50.40372554946954, energy: 1466.0003052837137, generation: 108, seed: 3256900100695934074}
