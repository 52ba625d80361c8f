format: creepture-genome/2
segments: 8
weights:
- [-1, 1, 0, 0, -1, -1, 0, -1, -1, 0, -1, 1, 0, 1, 0, 1]
- [1, 1, 0, -1, -1, -1, -1, 1, 1, -1, 1, -1, 1, -1, 1, 1]
- [1, 1, -1, -1, -1, -1, 1, -1, -1, 1, -1, -1, -1, 0, -1, 0]
- [1, -1, 1, 1, 0, -1, 0, -1, 1, -1, -1, -1, 1, 0, 0, -1]
- [1, -1, 1, -1, 1, 1, 0, -1, 1, 1, 1, 1, 1, 1, 1, -1]
- [0, 1, 0, -1, 0, -1, -1, 0, 0, -1, 0, 1, 0, 0, 0, 0]
- [1, 1, 1, 0, 0, 0, 1, 0, 0, -1, -1, 0, 0, 1, 1, 0]
- [0, -1, -1, -1, 1, -1, 0, 0, 0, 1, 1, -1, 1, -1, 0, -1]
- [0, 0, -1, -1, -1, 1, 0, 0, 0, -1, -1, 0, -1, -1, 1, -1]
- [0, 0, -1, -1, -1, 1, 1, 0, -1, -1, 0, -1, 1, 0, 1, 1]
- [-1, 1, 0, 1, 1, 1, 0, 0, -1, -1, 1, -1, 1, 1, -1, 1]
- [0, 1, 0, 1, 1, 0, 0, -1, 1, -1, 0, 1, 0, 0, 1, -1]
- [-1, 0, -1, -1, 1, 0, -1, 0, -1, 1, 1, -1, 0, 1, 0, 1]
- [1, -1, 1, 0, 0, 1, 1, 1, -1, -1, 1, -1, 0, 1, 1, -1]
- [1, -1, 1, 1, 0, 0, -1, 1, 0, 1, 0, 0, -1, 1, -1, 0]
- [0, 0, -1, 1, -1, -1, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1]
initial_state:
- [0.703, 0.421, -0.843, -0.215]
- [0.294, -0.409, -0.834, -0.564]
- [-0.636, 0.93, 0.257, 0.67]
- [-0.916, -0.691, 0.246, -0.478]
- [0.765, 0.142, -0.593, -0.962]
- [0.641, -0.442, 0.519, -0.783]
- [-0.174, 0.25, -0.522, 0.545]
- [-0.508, -0.256, 0.833, -0.472]
- [0.647, 0.734, 0.339, 0.725]
- [0.937, 0.621, 0.656, -0.855]
- [0.847, 0.374, -0.665, 0.875]
- [-0.016, -0.494, -0.492, 0.461]
- [-0.297, 0.896, 0.098, 0.528]
- [0.028, 0.788, -0.896, 0.112]
- [0.592, 0.593, 0.389, 0.854]
- [0.687, -0.96, 0.478, -0.04]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 1}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0}
  search: {algorithm: random, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, sigma: 0.3, cma_population: 0}
  genome: {encoding: direct}
result: {fitness: 2.968359100985003, distance: 5.175575256347656, energy: 3531.545848580245, generation: 131, seed: 1, stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
