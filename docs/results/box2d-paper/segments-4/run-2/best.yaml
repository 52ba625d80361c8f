format: creepture-genome/2
segments: 4
weights:
- [0, 0, 0, 0, 1, 0, 0, 0]
- [1, 1, 1, 1, 0, -1, -1, 1]
- [-1, 0, 1, -1, 0, -1, 0, 0]
- [-1, -1, 0, 0, 0, -1, -1, 0]
- [1, 0, -1, 0, 0, 1, 1, 0]
- [-1, -1, 0, 0, 1, -1, -1, -1]
- [-1, 0, 1, -1, 0, 0, 1, -1]
- [0, 0, 0, 0, 1, 0, -1, 0]
initial_state:
- [-0.7072005570393376, 0.07177368075980839, -0.356969256419875, 0.02284529095777687]
- [-0.8038795483008876, 0.7218930242861251, 0.38429277990282307, -0.8654291798171161]
- [0.22356244730061992, 0.22311783906185578, -0.5740674836751953, -0.7318928760592222]
- [0.2540267356498029, -0.5601931360269006, 0.8838011159274881, -0.994255973335048]
- [-0.7695967884661171, -0.41890279622901816, 0.8741342615997874, 0.2928342524810079]
- [-0.6749918845356623, -0.2932654835569328, -0.8124953737651357, -0.25139656255354836]
- [-0.16917612611871014, 0.772145322703555, -0.8761119313633283, -0.10676369340439518]
- [-0.5014927320504226, -0.6665147940610421, -0.6424891677567365, -0.3512074103963814]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 7160645893321386302}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0}
result: {fitness: 40.106941151375835, distance: 42.45894241333008, energy: 1881.601009563397, generation: 29, seed: 7160645893321386302}
