format: creepture-genome/2
segments: 4
weights:
- [0, 0, 1, 0, 1, 1, 1, -1]
- [1, -1, 1, 0, 1, -1, 0, 1]
- [1, 0, -1, 1, 0, 1, 1, -1]
- [-1, -1, 0, 0, 0, -1, 1, 1]
- [-1, 0, -1, 0, 0, 1, 0, 1]
- [0, 1, -1, 0, 0, 1, 0, -1]
- [-1, 0, -1, 1, -1, 0, 1, 0]
- [1, 0, -1, 1, -1, -1, 1, 0]
initial_state:
- [-0.5572690227675756, -0.022625997771320128, -0.9701999234828182, -0.31024734886801686]
- [-0.1609990745391868, 0.19241007880071104, 0.8250505724677848, 0.06366617147561549]
- [0.03223634778433504, 0.7294197354550565, -0.7820247479292335, 0.5308990231268348]
- [0.08010242813495783, 0.774937706528898, 0.9600547805897477, 0.09830492355314151]
- [-0.5808877903838363, 0.7247490601236233, -0.7510019188112884, 0.020585027018700117]
- [0.9200939083946339, 0.2871398203084139, -0.8662870545904006, -0.10030368391503922]
- [0.8158516585744218, 0.04920722289463168, 0.9779861751189435, 0.3346527192130143]
- [-0.914450150852721, 0.18692523456100996, 0.7882521716963434, -0.3018714327885001]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 560139479038078612}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0}
result: {fitness: 23.496672651966097, distance: 25.592063903808594, energy: 1676.313001473998, generation: 35, seed: 560139479038078612}
