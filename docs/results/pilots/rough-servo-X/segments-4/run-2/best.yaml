format: creepture-genome/2
segments: 4
weights:
- [-1, 1, -1, -1, 1, 1, 0, 1]
- [0, 1, 0, -1, 0, 0, 1, -1]
- [-1, 0, 0, 0, 1, -1, -1, -1]
- [1, 1, 0, 1, 1, 0, -1, -1]
- [1, 0, 0, -1, 0, -1, -1, 1]
- [0, 0, -1, -1, -1, 1, 0, 0]
- [0, 1, 1, 0, 0, 0, -1, 0]
- [0, -1, -1, -1, 0, 0, 1, 1]
initial_state:
- [0.9482440576508729, -0.128, -0.57, 0.882]
- [-0.186, -0.5977474282617249, -0.3132014652002893, 0.6982581947993938]
- [0.4998194646862877, -0.5793451284958147, 0.293, -0.00743476082751849]
- [-0.18886312586326176, 0.871, 0.16996786280010817, -0.06609801632534085]
- [-0.195, 0.09225288259175889, -0.049, 0.82]
- [-0.7695419961356611, -0.402, 0.758, 0.546]
- [0.7230153125903381, -0.7838997658427732, 0.1943676678904714, 0.6989697135990174]
- [0.853, -0.73, -0.289, 0.8360412311346253]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 7160645893321386302}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 107.71658363667186, distance: 116.51613235473633, energy: 5502.91036400234, generation: 52, seed: 7160645893321386302}
