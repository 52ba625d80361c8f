format: creepture-genome/2
segments: 6
weights:
- [1, -1, -1, 1, -1, -1, -1, 1, -1, 0, 1, 0]
- [0, 1, 0, 1, 0, -1, 0, 1, 0, 1, 0, 0]
- [1, 0, -1, -1, 1, 0, -1, 1, 1, 1, -1, -1]
- [1, -1, 0, 0, 0, -1, -1, -1, -1, 1, 0, -1]
- [0, 0, 0, 0, -1, 1, 0, 1, 0, 1, 1, -1]
- [0, -1, 1, 0, 0, -1, 1, 1, 1, 1, 0, -1]
- [0, 1, 1, -1, -1, 1, -1, 0, 0, -1, 1, 0]
- [-1, 1, 0, 1, -1, 0, -1, 1, -1, 0, 0, 0]
- [1, 0, 0, 0, 1, 1, -1, 0, 0, 1, -1, 1]
- [1, -1, 0, -1, 1, 0, -1, -1, 0, 1, 1, 0]
- [1, 0, 1, 0, 1, -1, 1, 0, -1, -1, -1, -1]
- [-1, -1, 0, 0, 1, 0, -1, -1, -1, 1, 0, -1]
initial_state:
- [0.141, -0.467, 0.246, 0.623]
- [0.15, -0.34239, -0.54, -0.425]
- [-0.535, 0.881, -0.164, 0.27324000000000004]
- [0.749, 0.278, -0.14698529999999999, -0.993]
- [-0.578, 0.398, 0.588, 0.779]
- [-0.522, -0.605, 0.729, -0.162]
- [0.182, -0.8276399999999999, -0.887, -0.056]
- [-0.137, 0.4339566, -0.407, 0.136]
- [-0.36, 0.35, 0.09405, 0.028]
- [-0.662, 0.568, 0.534, 0.824]
- [0.219, -0.909, -0.535, 0.703]
- [-0.154, 0.43461, 0.165, -0.192]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3831481070695059561}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 66.03634105040213, distance: 79.6396484375, energy: 8094.1487784992305, generation: 56, seed: 3831481070695059561}
