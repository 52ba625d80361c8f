format: creepture-genome/2
segments: 4
weights:
- [0, -1, 0, -1, -1, 0, 1, 0]
- [-1, 1, 0, 1, -1, -1, 1, -1]
- [-1, -1, 0, 1, -1, 1, 0, -1]
- [0, 0, 1, 1, 1, 0, -1, 0]
- [0, 1, -1, 1, 1, 1, 0, -1]
- [-1, 0, -1, 0, 1, 1, 0, 1]
- [-1, 1, 1, 1, -1, 0, 1, 1]
- [1, 1, 1, 1, -1, 0, 1, 0]
initial_state:
- [-0.37656589157787995, 0.4581046914884108, -0.37641489503873893, -0.15731691036951825]
- [0.26346098635076726, 0.8044932453627079, 0.04489310811782986, 0.8518283202423248]
- [0.6865582297854143, 0.6283627822359318, -0.8341126185322545, -0.31703560161259736]
- [0.9435859269061238, 0.317656050962573, -0.3325735892128252, 0.08877801426924747]
- [0.5667201792628508, 0.22056022708196837, 0.9760291635849832, -0.45117839840703505]
- [-0.7760626456869585, -0.9490137379294512, 0.6683702434133266, 0.22460266311402682]
- [-0.5271563939775331, 0.7572018366356195, 0.7201282611152305, 0.017595559411365154]
- [0.8943837163618324, -0.8130125464495948, -0.5049333735546633, 0.6712906073261093]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 9003}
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
  genome: {encoding: direct, wave_states: alternate, switch_after: 0}
result: {fitness: 32.68558721515902, distance: 34.984249057303835, energy: 1838.9294737158543, generation: 132, seed: 9003,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
