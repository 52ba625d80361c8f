format: creepture-genome/2
segments: 4
weights:
- [1, 1, -1, 1, -1, 0, -1, -1]
- [0, 0, 0, 1, -1, 0, 1, 0]
- [0, -1, 1, 0, 1, -1, 1, -1]
- [0, -1, 0, -1, 1, 0, -1, -1]
- [1, 1, 0, 1, 0, -1, -1, 1]
- [1, 1, 0, -1, -1, 1, 0, -1]
- [0, 0, 1, 1, -1, -1, 1, -1]
- [-1, 1, -1, 0, 0, 1, 1, -1]
initial_state:
- [-0.17307054766029178, -0.6640134190169757, 0.8231550704607529, -0.8567993994504903]
- [-0.8838091767501943, 0.0724517324224771, -0.14032993047151132, 0.5668994344480593]
- [0.9797563886843172, 0.8794773482348046, -0.13353109420438658, -0.49143650477052253]
- [-0.021780041850342158, 0.7234921167928128, -0.10134962196803114, -0.9081032483703675]
- [-0.3196106632469824, -0.7735550165780636, -0.2596597087089178, 0.966364665573223]
- [-0.5615881294374274, 0.1884539020941324, 0.7068444344484932, -0.2705851524031866]
- [-0.043920290064179066, -0.8431172382264016, -0.27752150718418855, 0.8488196023237056]
- [-0.5371037319165025, 0.30581285496895677, -0.5792178087825788, 0.9260965230760334]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 100, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 8922514844421172322}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 41.4, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.4492753623188406}
result: {fitness: 86.62632976996457, distance: 70.73189236491731, energy: 3834.4310471531276, generation: 74, seed: 8922514844421172322}
