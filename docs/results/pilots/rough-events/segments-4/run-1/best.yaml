format: creepture-genome/2
segments: 4
weights:
- [-1, 1, -1, 0, 0, 1, 0, 1]
- [1, 1, -1, 1, 0, 0, -1, 0]
- [1, -1, 0, 1, -1, 0, 1, 1]
- [1, 0, 1, 0, 0, 1, -1, -1]
- [1, 1, -1, -1, -1, 0, -1, -1]
- [0, 0, 1, -1, 0, -1, 0, -1]
- [0, 1, 0, 1, 1, -1, -1, 0]
- [1, 0, 0, 0, -1, 1, 1, 1]
initial_state:
- [0.5406043580285913, -0.20674547842397195, 0.3754021583096243, 0.9726791464257121]
- [0.14927558685353765, 0.6011012310852457, 0.8731825363560846, 0.3146618469538147]
- [-0.24562674448963828, 0.11874134459091579, -0.9204778493523542, -0.11676072644885882]
- [0.044185584273763734, 0.6366850987026856, -0.4369818459051533, 0.7438882428442378]
- [-0.9491362789594406, 0.8447671896501998, -0.5139460162963918, -0.17123058332853014]
- [-0.29204013035326115, 0.24964556325708523, -0.5541582101247395, 0.21377835758766595]
- [-0.9415515799624774, -0.49670148516184515, 0.3889790733237516, -0.21005854052595763]
- [-0.02005451486834852, 0.8910946718080486, -0.5508080609507693, -0.5207058438825689]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: contact_events, feedback_gain: 1.0,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 8922514844421172322}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 3.8785255632782114, distance: 16.571040952515744, energy: 5333.911927110452, generation: 59, seed: 8922514844421172322}
