format: creepture-genome/2
segments: 6
weights:
- [-1, 0, 0, 0, -1, 1, 1, 1, 1, 1, -1, 1]
- [1, -1, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]
- [1, 1, -1, 0, -1, -1, 0, -1, 1, -1, 0, -1]
- [-1, 0, -1, -1, -1, 0, 0, -1, 1, -1, -1, -1]
- [-1, 0, -1, 0, 0, 0, 0, -1, 0, -1, -1, 1]
- [-1, 1, -1, 1, -1, -1, -1, 1, 0, 0, 0, 1]
- [-1, -1, 1, 0, -1, -1, -1, -1, -1, -1, 1, -1]
- [0, 1, 1, 1, 1, -1, -1, 0, 0, 0, -1, 0]
- [0, 1, -1, -1, 0, -1, -1, -1, 1, 1, 0, 1]
- [-1, 1, 0, -1, 0, 1, 0, 0, -1, -1, 1, 1]
- [-1, -1, 1, -1, 0, 0, 0, 1, -1, 1, 0, 0]
- [0, 1, 0, 1, -1, 0, 1, -1, -1, 1, 1, -1]
initial_state:
- [-0.6989584506661943, -0.6663287974865635, -0.8089398189685861, 0.03428778536681605]
- [0.548, 0.07767828536629433, 0.3098475125794666, 0.18607227346388938]
- [-1.0, 0.2244571823776767, -0.2021130944761622, 0.795]
- [-0.928, -0.831, 0.238, -0.23381507278615493]
- [0.09817130686526249, 0.594391962689601, -0.5439185745045163, -0.3872927120276187]
- [0.444755412433531, 0.4500358368519981, 0.06257544363520223, 0.187]
- [-0.896093640266504, 0.047, 0.543, 0.526]
- [0.21185692752905405, -0.261, 0.232, -0.584]
- [-0.981886115589762, -0.8178891653646354, 0.0963521377715961, 0.627]
- [0.865, -0.18, -0.265, 0.27873977828430124]
- [-0.869, 0.09915293521405147, 0.7149473387507634, -0.834648705362807]
- [0.4795150705946345, -0.5374011177823936, -1.0, -0.034314300887730714]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 3954735775278399938}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 52.80338099651705, distance: 65.87791442871094, energy: 8083.067254482537, generation: 54, seed: 3954735775278399938}
