format: creepture-genome/2
segments: 4
weights:
- [0, 0, 1, 0, -1, 1, 1, 1]
- [0, -1, -1, 1, -1, 0, 1, 0]
- [-1, -1, -1, 0, 0, -1, 0, 0]
- [1, -1, -1, 1, 0, 1, 0, 1]
- [-1, 1, 0, 0, 0, 0, 0, -1]
- [0, 0, -1, 0, 1, 1, -1, 0]
- [1, 0, 1, -1, -1, 0, 1, -1]
- [1, -1, 1, 0, 1, -1, 1, 0]
initial_state:
- [-0.3902721710064037, -0.6569256963545895, -0.5607734929827277, 0.9408729744005402]
- [0.6473432775016761, 0.9588629259051149, -0.30715568120984393, 0.5926562161824214]
- [-0.3594468765333161, 0.1087445718552646, -0.37078772877068555, -0.9439359627279449]
- [-0.04823843117259852, 0.31103290783506976, 0.09361546598761086, 0.20489026964802304]
- [0.1225173720869086, -0.6804646035738737, -0.5194668702029921, -0.019475321145730806]
- [0.9961506973572642, -0.43165905740802546, 0.49233470620816644, -0.7468732977491224]
- [0.012368314082809029, 0.6921039890231995, 0.9635432648900728, -0.5231133946692502]
- [0.8249986023850566, 0.8232578324940414, -0.3768348699641426, -0.0815283169406594]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: contact_events, feedback_gain: 1.0,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 4868251178854234535}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 3.0889219049202485, distance: 13.304375572754644, energy: 5091.117346745054, generation: 19, seed: 4868251178854234535}
