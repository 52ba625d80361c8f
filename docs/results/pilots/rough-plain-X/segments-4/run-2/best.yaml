format: creepture-genome/2
segments: 4
weights:
- [-1, 1, 0, 0, 0, 0, -1, 1]
- [1, 0, 1, -1, -1, 1, 1, -1]
- [-1, -1, 1, 1, 1, -1, 1, -1]
- [1, -1, -1, 1, 1, -1, 0, -1]
- [1, 1, -1, -1, -1, 1, -1, 1]
- [0, 1, -1, -1, -1, 1, -1, 0]
- [-1, -1, 1, 1, -1, 0, -1, 1]
- [-1, 0, 0, -1, 0, 1, 1, -1]
initial_state:
- [0.8293875263205321, -0.135, -0.671755114407596, 0.5911527664418628]
- [-0.47625805393812165, -0.047774225065116346, 0.40288137914746663, -0.9020666132282819]
- [-0.3909184621282243, 0.926, -0.7015509999089744, 0.5054422301247448]
- [-0.652, 0.23, 0.014093890026638009, -0.522]
- [-0.9476778299426515, 0.17101201001550503, 0.9145229159578249, 0.7697366183360155]
- [-0.46402069969280346, 0.12234556170284516, 0.55, 0.6240048540681606]
- [-0.312, -0.79, -0.6389870850363051, -0.038946275365218413]
- [-0.7440537319604981, -0.48252008306128835, -0.2368619213458995, 0.98]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 7160645893321386302}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 77.72595110907868, distance: 91.34973526000977, energy: 5605.345810022309, generation: 58, seed: 7160645893321386302}
