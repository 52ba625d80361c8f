format: creepture-genome/2
segments: 4
weights:
- [-1, 1, 0, 1, 1, 1, 0, 1]
- [-1, 0, 1, 0, -1, -1, -1, 0]
- [-1, -1, 0, 1, 1, -1, -1, 0]
- [0, 0, 1, 0, 1, 1, -1, 0]
- [1, 0, -1, 0, 1, 1, -1, 1]
- [0, 1, 0, 0, 0, 0, 1, -1]
- [-1, 0, 0, 0, -1, 1, 1, -1]
- [0, 1, 1, -1, -1, -1, 1, 1]
initial_state:
- [0.6300596958021646, -0.7775747376622384, -0.356969256419875, 0.019654478886377058]
- [-0.7486646414375452, 0.9943920792414003, -0.6866319702622219, 0.49885624481007484]
- [0.11062533158976712, 0.3381914074326984, -0.5175915538703358, -0.7767837945478961]
- [-0.013995008262671771, -0.11774136439616276, -0.6522668017521407, -0.919801310998698]
- [-0.7779130237356751, -0.5232945074059383, 0.8627165783387144, 0.45526761944366595]
- [-0.8167547293907997, -0.9881957420084873, -0.6572137394142941, -0.3195633603748378]
- [-0.9842898910765325, 0.6099775088592383, 0.45046398143361066, 0.1710862618827962]
- [-0.719880415359468, 0.3469791102144952, -0.9341372798139915, -0.2737409530006839]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 7160645893321386302}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 50.28910216221582, distance: 52.71799945556746, energy: 1943.1178346813097, generation: 86, seed: 7160645893321386302}
