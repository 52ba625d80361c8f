format: creepture-genome/2
segments: 4
weights:
- [1, 0, 1, -1, 0, -1, 1, 1]
- [-1, -1, -1, -1, -1, 1, 1, 1]
- [0, 0, 0, 1, 1, -1, 1, 1]
- [0, 1, -1, 1, 0, 0, -1, -1]
- [1, 1, 0, 1, 1, 1, 0, -1]
- [1, 0, 0, -1, 0, -1, 1, 0]
- [-1, -1, 0, -1, -1, 1, 0, 0]
- [-1, 1, 1, 1, -1, 1, 1, 1]
initial_state:
- [-0.06629464893403376, 0.09773217847135096, 0.6704207341673012, -0.7569560202415728]
- [0.5135044286248347, 0.24605112172288468, 0.3407629293060015, 0.34552580494806606]
- [-0.13375743883405256, -0.9992345804663525, -0.44797391373557915, -0.9559444424088703]
- [0.7777598041506218, 0.15104048711254991, -0.784052127590108, -0.9287814632608645]
- [0.03022915925387039, 0.5856308336627862, 0.5723598009923703, 0.6618335815844996]
- [0.2964260086333183, -0.42202105443872584, 0.7928464800918238, 0.6681236362719337]
- [0.2745463938837008, -0.8904222171992471, 0.4555738814570719, 0.38644093137975927]
- [0.959298186497612, -0.5959574553733682, -0.7472203302381083, 0.9126610803944973]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 100, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 4868251178854234535}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 51.78333333333333, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 30.0,
    scale: 1.7380109430318635}
result: {fitness: 112.26495517195485, distance: 75.71241004388824, energy: 4695.320205624315, generation: 99, seed: 4868251178854234535}
