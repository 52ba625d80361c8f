format: creepture-genome/2
segments: 4
weights:
- [1, -1, 1, -1, 0, 1, 0, 1]
- [-1, 0, -1, -1, -1, 1, 1, -1]
- [-1, 1, -1, -1, 0, -1, -1, 0]
- [0, 0, 1, 0, 1, 0, 0, 0]
- [0, -1, -1, -1, 1, 1, -1, -1]
- [0, 0, -1, 0, 0, 1, 0, 1]
- [1, 0, 1, -1, -1, 0, 1, -1]
- [1, -1, -1, -1, 0, 1, 1, -1]
initial_state:
- [0.3300742440760118, 0.582647327861364, -0.547878717886121, 0.9590141256229]
- [-0.6066449869548762, 0.7603700106534652, -0.9482300500129431, 0.274537690850078]
- [-0.7647507421043384, 0.5412809674800464, 0.3845328933472335, -0.351676042474834]
- [0.6151122020772866, 0.4922271918348199, -0.4343746185972355, -0.497795669692632]
- [0.22195683492134521, -0.5361735607903824, -0.3024285046409491, 0.7412409214528823]
- [-0.6530318098216412, -0.6182728160521851, 0.4762658905312131, 0.6561435673491888]
- [-0.21186691876028402, -0.9152470530284718, -0.7126505625551162, -0.10794983457339166]
- [-0.5069748372247651, -0.2852293512041161, -0.10411102592465636, -0.02860099762815231]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 1118103096167917567}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0}
result: {fitness: 41.97488833637006, distance: 44.27334976196289, energy: 1838.769140474264, generation: 139, seed: 1118103096167917567}
