format: creepture-genome/2
segments: 4
weights:
- [1, -1, 1, 0, -1, -1, 1, 0]
- [1, -1, 1, 1, 0, 1, 1, 0]
- [0, 0, 1, 1, 0, -1, 0, -1]
- [1, 1, 0, 0, 1, -1, -1, -1]
- [-1, 1, -1, -1, -1, 0, -1, 1]
- [1, -1, 1, -1, -1, -1, 0, 1]
- [0, -1, 1, 0, 0, 0, 0, 0]
- [0, -1, -1, 0, -1, -1, 0, 1]
initial_state:
- [-0.018357050706329314, 0.3004925766977571, -0.7161627647926512, -0.5438782502826841]
- [0.15132159824272814, 0.6255667030678769, -0.6104541931597873, 0.3792159673775972]
- [0.922240767425994, -0.5652193417164955, 0.9648570543363612, 0.5375481156666915]
- [0.08010242813495783, 0.774937706528898, 0.9666298221037768, 0.10728497292836146]
- [-0.5808877903838363, 0.7363216061416641, -0.7536199316781506, 0.01885447706784199]
- [-0.41803560673858975, 0.35194638212945684, 0.2282775935158453, -0.9788736863456569]
- [-0.35595844752492106, -0.22050709667358456, -0.25843702363992865, 0.8371707498165493]
- [-0.34281722768103956, 0.6134883785183001, -0.2595158976185207, -0.010426198051220022]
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
result: {fitness: 44.57128366591776, distance: 46.88175582885742, energy: 1848.3777303517295, generation: 125, seed: 560139479038078612}
