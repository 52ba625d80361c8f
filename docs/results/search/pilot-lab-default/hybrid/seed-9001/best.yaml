format: creepture-genome/2
segments: 4
weights:
- [-1, 1, -1, -1, 0, 0, -1, 0]
- [1, -1, 1, -1, -1, 0, -1, -1]
- [0, 0, 0, 1, 0, -1, 0, 0]
- [0, -1, 0, -1, 1, -1, 0, 0]
- [-1, 1, -1, 0, -1, -1, 0, -1]
- [0, 0, 1, -1, 1, -1, 1, -1]
- [0, 0, 0, 0, -1, 0, 1, 0]
- [0, 0, 0, -1, 1, -1, 1, -1]
initial_state:
- [-0.8202085611081057, -0.25381473233459895, -0.4913991413668397, -0.406192925377296]
- [-0.428711734996154, 0.024384557361888985, 0.5613032812450838, 0.9963280285135196]
- [0.10602885318986788, -0.9384702026450574, 0.5576552615036325, 0.4523973826993668]
- [0.35439230594370064, -0.8960949997548094, -0.6211317406759505, -0.9417952727052807]
- [-0.8214919454119836, 0.4813761162845304, -0.9039539997887451, -0.5724555380135558]
- [0.7500235668614141, 0.23455752656153184, 0.09119697748867717, -0.22176298539562275]
- [0.7992834281420351, -0.8103281447283394, 0.29004954123074067, 0.7587538622917177]
- [0.6042200379185023, -0.9192707936979885, -0.870759320304554, -0.2328895609120999]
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
  genome: {encoding: wave, wave_states: alternate, switch_after: 30}
result: {fitness: 41.88305803885095, distance: 44.263860309016785, energy: 1904.6418161326683, generation: 91, seed: 9001,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
