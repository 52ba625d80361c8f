format: creepture-genome/2
segments: 6
weights:
- [-1, 0, -1, 1, 0, 1, 0, 1, 1, 0, 0, 0]
- [0, 1, 0, -1, 0, 0, 0, 0, -1, 1, 1, 0]
- [0, -1, -1, 1, 0, 0, 1, -1, 0, -1, -1, 0]
- [1, 0, -1, 0, 1, 0, 0, -1, 1, -1, 0, 0]
- [1, 1, 1, -1, 1, 1, 1, -1, -1, -1, -1, 0]
- [-1, -1, -1, 0, 0, -1, -1, -1, -1, 0, 1, -1]
- [0, -1, 1, 1, 1, 0, 0, 1, 0, 1, 0, 1]
- [-1, 0, -1, 0, 1, -1, 0, -1, 1, 1, -1, -1]
- [0, -1, 1, 0, -1, 0, -1, -1, 0, 1, 0, 1]
- [-1, 1, 0, -1, 1, 0, -1, -1, -1, 1, 0, -1]
- [0, -1, -1, 0, 1, -1, -1, 0, -1, -1, -1, -1]
- [0, 1, -1, -1, 1, 1, -1, 0, 1, 1, 1, 0]
initial_state:
- [-0.403, -0.363, 0.806, 0.796]
- [-0.5139458015227295, -0.01923336367114526, -0.052, -0.425]
- [0.5019931578121923, -0.6237201083448808, -0.5193339608296011, -0.923]
- [-0.633, 0.28273000546653987, 0.922, -0.4519885910381591]
- [-0.126, -0.9671179576255162, 0.16841762076598257, 0.57]
- [-0.9447597932425097, -0.62601065597418, -0.165, 0.771]
- [-0.876, -0.7836593146228518, -0.291, -0.523]
- [-0.253, -0.2681842297138685, -0.32994641440397565, 0.013232074019703832]
- [0.08848263844941362, 0.152, -0.07915547606908034, 0.086]
- [1.0, -0.06030971061305843, 0.85, 1.0]
- [-0.76, -0.201, -0.08844463405107603, 0.214]
- [0.2551152561076275, 0.36933691963602616, 0.7662970754856633, -0.82]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 3831481070695059561}
  body: {engine: box2d, segments: 6, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 40.744674088919844, distance: 61.34526062011719, energy: 8143.369517403527, generation: 57, seed: 3831481070695059561}
