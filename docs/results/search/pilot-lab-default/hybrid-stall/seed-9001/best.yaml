format: creepture-genome/2
segments: 4
weights:
- [1, 0, 1, -1, 0, 1, -1, 0]
- [1, 0, 1, 0, -1, 0, 0, 0]
- [0, -1, 1, 1, 0, -1, 0, 0]
- [-1, 1, 0, 0, 1, 0, 0, 0]
- [0, 0, 0, -1, 1, 0, -1, 1]
- [0, 0, -1, 0, 0, 1, 1, 0]
- [0, -1, 0, 0, 0, 0, -1, 1]
- [-1, 0, 0, 0, 0, 0, 1, 0]
initial_state:
- [0.3932875512193615, -0.25381473233459895, -0.4913991413668397, -0.39771744315710517]
- [-0.4334591306940148, 0.24116469219056677, -0.9942744526622275, -0.3274983621849772]
- [-0.6788632501560402, 0.22485039936172538, 0.1763134200773091, -0.28345569566845225]
- [-0.8491024661414442, -0.9188539637370312, -0.7122501264284024, 0.2217782089855235]
- [0.42438366411171163, -0.8824277919927647, -0.9160427038599108, -0.564642092238154]
- [0.7601621141938893, 0.23455752656153184, -0.46517876514307344, -0.9287000939756246]
- [-0.9719884661943665, -0.6681829111713002, -0.007191329956966586, 0.742033883698597]
- [0.5735102964594093, 0.288532973466726, -0.8602348217349344, -0.08307870926471587]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 9001, elite_fitness: latest}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0, jitter_draw: fixed, jitter_seed: 0}
  search: {algorithm: ga, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, emitters: 5, patience: 1, learning_rate: 0.1, sigma: 0.3, cma_population: 0,
    restart: none}
  genome: {encoding: wave, wave_states: alternate, switch_after: 75, switch_from: population, switch_patience: 15}
result: {fitness: 36.49451122206169, distance: 38.85614854217517, energy: 1889.3098560907843, generation: 91, seed: 9001,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
