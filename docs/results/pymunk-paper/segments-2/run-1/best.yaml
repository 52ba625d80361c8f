format: creepture-genome/2
segments: 2
weights:
- [1, 0, -1, 1]
- [-1, 1, 1, 1]
- [-1, -1, 1, -1]
- [-1, 1, 0, 0]
initial_state:
- [-0.716919986377841, 0.38822863839787924, -0.10650013124270631, 0.18973201493562697]
- [0.9621633617450317, 0.06876243761884213, 0.8203601675571014, -0.7444199844233296]
- [-0.2108887487928147, 0.5406800729443304, 0.7828738628016878, 0.9229201452841236]
- [-0.13070840582646115, 0.6826899294368942, -0.23811136675354763, -0.8994421062607686]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 290143582464564963}
  body: {engine: pymunk, segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 47.535460489293214, distance: 49.977748440365616, energy: 976.915180428962, generation: 76, seed: 290143582464564963}
