format: creepture-genome/2
segments: 8
weights:
- [0, -1, 0, -1, -1, 0, 1, -1, 1, 1, 0, 1, -1, -1, 1, 1]
- [1, -1, -1, 0, 0, -1, -1, 0, 1, 0, 1, 1, 0, 1, 0, 0]
- [1, -1, 1, 0, 0, 0, -1, 0, 1, 1, 0, 0, 1, 1, -1, -1]
- [-1, -1, 1, 1, 1, 0, -1, 0, 0, 0, 1, -1, 1, 1, 1, 1]
- [-1, 0, -1, -1, 0, 1, 0, 1, -1, 0, 0, 0, -1, -1, 1, 1]
- [-1, 1, 0, -1, 1, -1, 0, 1, 0, -1, 1, 1, -1, -1, 1, 0]
- [1, -1, 0, -1, -1, -1, 0, 1, 0, -1, -1, 0, 0, 1, 0, -1]
- [1, -1, 1, 0, -1, -1, 1, -1, 1, -1, -1, 0, 1, 1, -1, 1]
- [-1, 0, -1, 1, 0, 0, 1, -1, 0, 1, -1, 0, -1, 1, 1, 0]
- [1, -1, 0, 0, 1, 1, -1, -1, -1, 0, 0, 0, 1, 0, 0, -1]
- [-1, 0, 1, -1, 1, -1, 1, 0, 0, -1, 0, 1, 0, -1, 1, 0]
- [-1, 0, 0, 0, 0, -1, 0, 0, 1, 1, -1, 0, 0, -1, 0, 1]
- [1, 1, 1, 1, 0, 0, 1, 1, 1, 1, 0, -1, 0, 1, 1, 0]
- [1, 0, 0, 1, 1, 1, 0, -1, -1, 0, 0, -1, 1, -1, 1, 1]
- [-1, 1, 1, -1, -1, 1, 1, -1, 0, 0, 1, 1, -1, -1, 0, -1]
- [0, -1, -1, 1, 1, 1, -1, 0, -1, 1, 0, 0, 1, 1, 1, 1]
initial_state:
- [0.56331, 0.669, -0.973, -0.5263716]
- [-0.152, -0.703, -0.968, -0.763]
- [-0.598, 0.782, 0.087, 0.139]
- [0.872, 0.0, -0.8919900000000001, -0.71609]
- [-0.348, -0.0639936, -0.56529, 0.9399059999999999]
- [-0.133, 0.165, 0.503, -0.19897]
- [0.688, -0.801, -0.08217, 0.27]
- [0.684, -0.416, -0.30602999999999997, -0.059]
- [0.844, 0.16, -0.36828, 0.212]
- [0.41207999999999995, 0.44541000000000003, -0.009, 0.955]
- [-0.966, -0.94644, -0.518, 0.704]
- [0.503, -0.633, -0.51, 0.317]
- [0.89688, 0.575, -0.706, -0.48]
- [-0.443, 0.441045, 0.551, -0.18216]
- [0.703, 0.53262, 0.725, -0.678]
- [-0.326, 0.038, -0.374, -0.864]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 4568533196201087347}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 244.22105444552088, distance: 318.62596130371094, energy: 21679.96576267638, generation: 148, seed: 4568533196201087347}
