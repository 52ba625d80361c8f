cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
  feedback_tau: 0.1}
ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
  points: 2, mutation: original, state_grid: 0.001, seed: 594432078967048507, elite_fitness: latest}
body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, circle_spacing: 3.25,
  pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0, drive: servo,
  servo_gain: 10.0, servo_span: 150.0, damage: ''}
world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
  terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0, terrain_seed: 0,
  terrain_draw: fixed, numerics: portable}
fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
  measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0, jitter_draw: fixed, jitter_seed: 0, jitters_from: 0}
search: {algorithm: ga, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
  tournament: 4, initial: 100, qd_offset: -100.0, emitters: 5, patience: 1, learning_rate: 0.1, sigma: 0.3, cma_population: 0,
  restart: none, stall_generations: 0}
genome: {encoding: direct, wave_states: alternate, switch_after: 0, switch_from: population, switch_patience: 0, switch_sigma: 0.0}
