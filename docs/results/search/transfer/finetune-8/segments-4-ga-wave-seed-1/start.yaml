format: creepture-genome/2
segments: 8
weights:
- [1, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [1, -1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [-1, -1, 0, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, -1, 1, -1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, -1, -1, 0, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, -1, 1, -1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, -1, -1, 0, -1, -1, -1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, -1, 1, -1, 1, -1, 0, 0, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, -1, -1, 0, -1, -1, -1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, -1, 1, -1, 1, -1, 0, 0, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, -1, -1, 0, -1, -1, -1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, -1, 1, -1, 0, 0]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, -1, 0, -1, -1, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, -1, 1, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, -1, 0, -1]
- [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 1, -1]
initial_state:
- [0.603, -0.775, -0.19602, 0.18]
- [0.5712299999999999, 0.831, 0.99687, 0.008]
- [0.6471428571428572, -0.5358571428571429, -0.12530857142857144, 0.09700000000000002]
- [0.4285928571428571, 0.75, 0.7988885714285715, 0.13805052857142858]
- [0.6912857142857143, -0.29671428571428576, -0.05459714285714287, 0.013999999999999985]
- [0.28595571428571426, 0.6689999999999999, 0.600907142857143, 0.26810105714285715]
- [0.7354285714285713, -0.05757142857142855, 0.01611428571428572, -0.069]
- [0.14331857142857138, 0.588, 0.40292571428571433, 0.3981515857142857]
- [0.7795714285714286, 0.1815714285714285, 0.08682571428571428, -0.152]
- [0.0006814285714285551, 0.507, 0.20494428571428577, 0.5282021142857143]
- [0.8237142857142857, 0.4207142857142857, 0.15753714285714288, -0.23500000000000004]
- [-0.14195571428571432, 0.426, 0.0069628571428571595, 0.6582526428571429]
- [0.8678571428571429, 0.6598571428571428, 0.2282485714285714, -0.31799999999999995]
- [-0.2845928571428571, 0.34500000000000003, -0.19101857142857134, 0.7883031714285714]
- [0.912, 0.899, 0.29896, -0.401]
- [-0.42723, 0.264, -0.389, 0.9183537]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 48, elites: 30, crossover_rate: 0.7, mutation_rate: 0.01, mutation_range: 0.01, crossover: original,
    points: 2, mutation: original, state_grid: 0.001, seed: 1}
  body: {engine: box2d, segments: 8, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0}
  search: {algorithm: cma-es, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, sigma: 0.1, cma_population: 0}
  genome: {encoding: direct}
result: {}
