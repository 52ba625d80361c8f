format: creepture-genome/2
segments: 5
weights:
- [1, 1, -1, -1, 1, 0, 0, 0, 0, 0]
- [-1, -1, 0, 0, 1, 1, 1, 1, 0, 1]
- [0, 1, 0, 1, 1, 0, 1, 0, 0, 1]
- [-1, 1, 0, 0, 0, 0, -1, 0, 1, 1]
- [0, 1, -1, 1, 0, -1, -1, -1, -1, -1]
- [-1, 1, -1, -1, -1, -1, -1, 1, 0, -1]
- [-1, 0, 1, -1, -1, -1, -1, 0, -1, -1]
- [-1, -1, 1, -1, 0, -1, -1, -1, 1, 0]
- [-1, 0, 0, 1, -1, 1, -1, -1, 0, -1]
- [-1, -1, 0, 0, 1, -1, -1, 1, -1, -1]
initial_state:
- [-0.2915830195131712, 0.9163577804806917, 0.3761601642238873, 0.008021839100606687]
- [-0.2639919797645403, 0.9158389567391179, -0.24517911319249042, -0.3525812324192178]
- [0.4725042873586589, 0.23591829610623258, 0.024793566862665584, -0.02270503218732922]
- [0.9724942287247307, -0.008420252225236008, -0.9347013473527743, 0.664332054710215]
- [0.5337341158483595, 0.06629814840606874, 0.6545831092659969, 0.4863623093613174]
- [0.13522228790775792, -0.4730758278880712, -0.7271064107147955, -0.024039911228852223]
- [0.6549916742075879, 0.9307397007876697, -0.19707827024943295, 0.10766527838525008]
- [0.8553708146404029, 0.20528494910497863, 0.30406041072498685, -0.4726235745031062]
- [-0.4953741557004073, -0.5526427261996726, -0.975458021889307, -0.857399318450318]
- [-0.05781592024621296, 0.8173829215852702, -0.836587606641966, 0.14346347233092266]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 4214997198930246686}
  body: {engine: box2d, segments: 5, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 37.84252686860677, distance: 40.084686279296875, energy: 2242.1594106901034, generation: 113, seed: 4214997198930246686}
