format: creepture-genome/2
segments: 4
weights:
- [-1, -1, -1, -1, 0, 0, -1, -1]
- [1, 1, -1, 0, -1, 0, 1, 0]
- [0, 0, 1, 1, 0, -1, 0, 0]
- [0, 1, 0, -1, 1, 0, -1, -1]
- [-1, 1, -1, -1, 0, 1, -1, 1]
- [-1, -1, -1, -1, -1, -1, 1, 1]
- [0, -1, 0, 0, -1, -1, -1, -1]
- [-1, 1, 1, -1, -1, 1, 0, -1]
initial_state:
- [-0.687566683738419, 0.42206315583628884, 0.12731254704066286, -0.7874874857314611]
- [0.20909118812737515, 0.11762861626893262, 0.7332506600051744, -0.15239490238981812]
- [0.6572105571005671, -0.32816602980891885, -0.5695503088911414, 0.32711952784893533]
- [0.09061627571159202, -0.1873424297712981, -0.5308492724139695, 0.23992764398618674]
- [0.8497901322715761, 0.569117249182978, -0.24292636727767106, 0.052145566057861165]
- [-0.47117906715436775, 0.2673591537649288, -0.2804556985681794, -0.3186258476198489]
- [0.42639354524906936, -0.4080511401819047, -0.9100589047761122, 0.7842591883494111]
- [-0.7584226747212915, 0.48536464374171534, 0.7615050575776151, 0.13485461363658288]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 9001}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0}
  search: {algorithm: ga, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, emitters: 5, patience: 1, learning_rate: 0.1, sigma: 0.3, cma_population: 0,
    restart: none}
  genome: {encoding: wave, wave_states: alternate, switch_after: 30, switch_from: best}
result: {fitness: 48.01292080926328, distance: 50.35374350784347, energy: 1872.6581588641545, generation: 114, seed: 9001,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
