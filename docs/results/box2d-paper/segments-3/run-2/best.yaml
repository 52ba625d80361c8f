format: creepture-genome/2
segments: 3
weights:
- [0, 1, 1, -1, -1, -1]
- [-1, 0, 0, 1, -1, -1]
- [1, 0, -1, 1, 0, 1]
- [-1, 0, -1, -1, 1, 1]
- [-1, 1, -1, -1, -1, 1]
- [0, 1, 1, 1, 1, 0]
initial_state:
- [-0.358243464321343, 0.3306838831601979, 0.8135497373991922, -0.5039424254553544]
- [-0.9522891191232266, -0.2295863690332196, -0.017102823242375553, -0.4699946311467402]
- [-0.9816431877055478, 0.958707406832928, 0.4120860430488562, -0.6581314139936009]
- [-0.9571212120838102, 0.5239481212153154, 0.24200318713760405, 0.09886577129189988]
- [-0.21129092339722444, 0.8249808520711259, -0.7078180550973292, -0.9610206395325926]
- [0.46004784501323803, -0.4261398632593103, -0.803365796516261, -0.5829581924955649]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 1146155497846456982}
  body: {engine: box2d, segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0}
result: {fitness: 37.10878119395255, distance: 39.50309944152832, energy: 1436.5909485454629, generation: 50, seed: 1146155497846456982}
