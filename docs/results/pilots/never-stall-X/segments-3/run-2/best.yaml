format: creepture-genome/2
segments: 3
weights:
- [0, 0, 0, -1, 0, -1]
- [0, 1, 1, -1, -1, 0]
- [0, -1, -1, 1, 0, 1]
- [-1, -1, -1, 0, 1, 0]
- [0, 1, -1, -1, 0, -1]
- [1, -1, 1, 1, 1, 1]
initial_state:
- [0.32759593583070534, -0.6975126033858453, 0.12369734663094277, -0.02610268884487771]
- [-0.2569086097524329, 0.7720289071936436, 0.86, -0.9232125216123509]
- [-0.493, 0.449, -0.7345735462169076, 1.0]
- [0.4133455634510113, -0.2580907486058678, -0.72, 0.576]
- [-1.0, -0.9402284234065315, -0.452, 0.2378809231877053]
- [-0.6508242795086605, -0.028032293839989494, 0.3210677809560179, -0.3945496292733253]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 1146155497846456982}
  body: {engine: box2d, segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 364.66270883905526, distance: 410.3187427520752, energy: 8410.079536235091, generation: 144, seed: 1146155497846456982}
