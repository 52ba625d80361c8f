format: creepture-genome/2
segments: 4
weights:
- [1, 0, -1, 0, 0, 1, 0, -1]
- [1, -1, 0, 1, 1, 0, 0, -1]
- [-1, 1, 1, 0, 1, 1, 0, -1]
- [1, 0, -1, 1, 0, -1, 0, 1]
- [1, 0, -1, -1, 0, -1, 1, 1]
- [1, -1, 1, -1, 1, 1, 0, -1]
- [-1, 0, 1, 0, 0, -1, 1, 0]
- [0, 0, 0, -1, 0, 1, 1, 0]
initial_state:
- [-0.25345932630431295, 0.14452573837899463, 0.2340828235528607, 0.45782425749613953]
- [0.950552964770861, 0.2983538644539916, 0.8705510810136594, 0.6659551933344177]
- [0.6696371582362898, 0.40427629296759693, -0.24637141575994362, -0.676094811598127]
- [-0.43400360429433044, -0.1339271821393336, 0.38223134084546545, -0.3734069411109659]
- [0.8310499645657228, 0.28024828077150565, 0.8404455037081952, 0.28123421017276706]
- [-0.3906296802560975, -0.40146515001894945, 0.23521854648979548, 0.012150611583205009]
- [0.6082340483903049, 0.23634795482846704, -0.8111738748131258, -0.004658257610901644]
- [-0.7330463138122759, -0.8228730727494249, -0.3587031308412374, -0.528275387568375]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 9002}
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
result: {fitness: 37.76267963673104, distance: 40.05965039188593, energy: 1837.576604123911, generation: 91, seed: 9002, stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
