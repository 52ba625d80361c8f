format: creepture-genome/2
segments: 4
weights:
- [-1, 1, -1, 0, 0, 1, 1, 1]
- [0, -1, 1, 1, -1, -1, 1, 1]
- [0, -1, 0, 0, 1, 1, 1, -1]
- [1, 1, -1, -1, 1, 1, 0, 0]
- [1, 0, -1, 1, -1, 1, 1, 1]
- [-1, 1, -1, 1, -1, -1, 0, 1]
- [-1, -1, 1, -1, -1, -1, 1, 0]
- [0, -1, 1, 0, -1, 1, 0, 1]
initial_state:
- [-0.9516838626839412, -0.9349223108594675, 0.0937713441768771, -0.9371395329599082]
- [-0.9059115555750774, 0.8442248108422448, 0.8641976257643634, -0.1553323594179368]
- [-0.12495066447383019, 0.48654367632602513, 0.6228565055135402, -0.6358277717941774]
- [-0.3635294803431275, -0.020856160465156925, -0.43963619414629895, -0.4802532212431428]
- [-0.06432076540253617, -0.14146783351421702, -0.42606225693642535, 0.6397498777664163]
- [0.7929277670177135, 0.9214042693856677, 0.15343514920935833, 0.3962030764226374]
- [0.40503327578671916, -0.3008572520952245, -0.9105920298995988, -0.5346507662738109]
- [0.40304230031623933, 0.9583545930179035, 0.7627332113010798, -0.07232858011705261]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 100, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 4868251178854234535}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 29.766666666666666, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0,
    scale: 2.015677491601344}
result: {fitness: 69.87131285504054, distance: 51.89024372607384, energy: 2769.2329056905796, generation: 86, seed: 4868251178854234535}
