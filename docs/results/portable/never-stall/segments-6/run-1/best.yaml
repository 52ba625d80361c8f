format: creepture-genome/2
segments: 6
weights:
- [0, -1, 0, 1, 1, 1, -1, 1, 1, 1, -1, 1]
- [1, 1, 1, -1, 0, 0, -1, 1, 1, -1, 1, 1]
- [1, 0, -1, -1, 0, 0, -1, -1, 0, -1, -1, -1]
- [1, -1, -1, 0, 0, 0, 0, 0, -1, 0, -1, 1]
- [-1, 1, -1, -1, -1, 1, 0, 1, -1, 1, -1, 0]
- [-1, 1, -1, 0, -1, 1, 1, -1, 0, 0, 1, 0]
- [-1, 0, 1, 1, -1, -1, 0, 1, 1, -1, 1, 0]
- [1, -1, 1, 0, 1, 0, -1, 0, 1, -1, 0, 1]
- [0, 0, -1, -1, 1, -1, 1, 0, 0, 1, -1, 0]
- [-1, 0, 0, -1, -1, 1, 1, -1, 0, 0, 0, 0]
- [1, 1, 1, 0, -1, 1, 1, 0, 0, -1, -1, -1]
- [-1, 0, 1, 0, 0, 1, 1, 1, 0, 1, 0, 1]
initial_state:
- [-0.299, -0.074, 0.7979400000000001, -0.278]
- [-0.665, 0.051, -0.5454, -0.425]
- [-0.397, 0.153, -0.574, -0.07878]
- [0.19107000000000002, -0.03, 0.408, 0.00707]
- [-0.82214, -0.812, 0.9207000000000001, 0.302]
- [0.566, 0.816, -0.23634000000000002, 0.009]
- [0.89385, 0.33229000000000003, -0.76626, 0.706]
- [-0.813, -0.189, -0.407, -0.34401509999999996]
- [0.18315, 0.998, 0.462, 0.473]
- [0.999, -0.0088209, -0.614, 0.295]
- [0.6171099999999999, 0.011, 0.752, 0.9645499999999999]
- [-0.154, -0.3, 0.129, 0.475]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 3831481070695059561, elite_fitness: latest}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0, jitter_draw: fixed, jitter_seed: 0, jitters_from: 0}
  search: {algorithm: ga, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, emitters: 5, patience: 1, learning_rate: 0.1, sigma: 0.3, cma_population: 0,
    restart: none, stall_generations: 0}
  genome: {encoding: direct, wave_states: alternate, switch_after: 0, switch_from: population, switch_patience: 0, switch_sigma: 0.0}
result: {fitness: 275.0772563949368, distance: 301.73472595214844, energy: 16266.299476088381, generation: 137, seed: 3831481070695059561,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
