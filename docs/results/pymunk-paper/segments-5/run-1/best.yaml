format: creepture-genome/2
segments: 5
weights:
- [0, 1, -1, 1, -1, 1, -1, -1, -1, -1]
- [-1, 1, -1, -1, 0, -1, 0, 1, 0, 0]
- [-1, 0, 0, 0, 1, -1, -1, 1, 1, 0]
- [-1, 1, 0, -1, 0, 0, 1, -1, 1, 0]
- [1, 0, 0, 1, 1, 1, 0, 0, 1, 0]
- [-1, -1, -1, -1, 0, 1, 1, 0, 0, 0]
- [0, -1, 0, 0, 0, 1, 1, 1, 1, -1]
- [1, -1, 0, 1, -1, 1, 0, 1, -1, 0]
- [0, 1, -1, 1, 0, 1, -1, 1, -1, -1]
- [-1, 1, 1, 0, 1, 1, 1, 1, 1, 0]
initial_state:
- [0.3663480299933205, 0.45083143748598853, 0.7678105242999306, -0.8491381296801319]
- [0.7357290045568835, 0.7112169830113658, -0.47733547957746986, -0.1575154143898186]
- [-0.5421603378082266, 0.8090358262170901, 0.02896876417839369, 0.6576822263005473]
- [0.25455456762971496, -0.15998014157145393, -0.7431943178725635, 0.18434312546245213]
- [-0.5276673201290645, -0.08819423462369902, -0.5770951695909953, -0.4552861639086516]
- [0.7711926158197786, 0.6707532769127077, 0.32772137404667967, -0.9610158805719555]
- [-0.8284309182106832, -0.43559144378338166, 0.5197428586681301, -0.31046694280753656]
- [-0.82250501851235, -0.9275596535752582, -0.2437763517090424, 0.44237254337469833]
- [-0.6350150826368479, 0.8239257952503903, 0.4027693768354024, 0.22402128479441893]
- [-0.3158643790458054, -0.85480323786664, 0.7866718453746226, -0.020060178130228562]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 4331931061779238879}
  body: {engine: pymunk, segments: 5, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 30.118233880342775, distance: 32.396519607722006, energy: 2278.28572737923, generation: 141, seed: 4331931061779238879}
