format: creepture-genome/2
segments: 4
weights:
- [0, 0, -1, -1, 1, 1, 1, 1]
- [0, 0, 0, 0, 1, 0, -1, 1]
- [-1, 1, 1, 1, 0, 0, 0, 0]
- [1, 1, -1, 0, 1, 0, -1, -1]
- [1, 0, -1, 0, -1, 1, -1, 1]
- [0, -1, 0, -1, 1, -1, 1, 1]
- [-1, 1, 1, 1, 0, 1, 1, 0]
- [1, 0, -1, -1, -1, 0, 1, 1]
initial_state:
- [-0.8165102301565322, -0.3401068876555705, -0.273, 0.01624435291096815]
- [-0.10180139332823179, 0.33627253652962485, -0.8998945146114123, 1.0]
- [-0.1848048224865678, 0.0002865639768019901, -0.7184148010159783, -0.598836030789251]
- [-0.21248787810760653, 0.49504580071696036, 0.357, -0.47457690312817746]
- [0.15087157855369535, 0.39177986396915326, -0.204, 0.5514338658412313]
- [0.116, -0.439, 0.6888378491779391, -0.09122932195860406]
- [0.5992911401980361, 0.655, -0.9306359616110687, -1.0]
- [-0.6514285739212083, -0.812, 0.273352700839001, -0.6078045587428443]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 560139479038078612}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 120.0, gamma: 0.01, distance: head, energy: drive, windows: 4, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 302.6765921290976, distance: 387.7940559387207, energy: 11081.398502133916, generation: 150, seed: 560139479038078612}
