format: creepture-genome/2
segments: 4
weights:
- [-1, 1, 1, -1, -1, 1, 0, -1]
- [0, 0, 0, 1, 0, 1, 1, 1]
- [-1, -1, 1, 1, -1, -1, 0, 0]
- [0, 1, -1, -1, -1, 0, 1, -1]
- [1, 1, 1, 1, 0, -1, 1, 0]
- [-1, 0, 1, 1, 1, 1, 0, 1]
- [0, 1, 0, 0, 0, -1, -1, -1]
- [-1, 0, 0, 1, 0, -1, 1, 1]
initial_state:
- [0.5406043580285913, -0.20674547842397195, 0.3754021583096243, 0.8554055180521283]
- [0.904285965318681, 0.2891285591489303, 0.038883784416910316, 0.8429762044013516]
- [-0.017130762545286782, 0.793785427858916, 0.8144794154070636, -0.3604141063921378]
- [0.03970481088655187, 0.8492821243250965, -0.7767581682085043, -0.9432884116507083]
- [-0.8871179997711445, 0.1378821432952062, -0.24947394673618106, -0.7335754688444869]
- [-0.9808581257715265, -0.8614392181306019, -0.7934869172895314, 0.21377835758766595]
- [-0.11034942221712862, -0.8057474971716003, 0.6437117768253513, 0.07478883992959529]
- [-0.8145947489614977, -0.7132719339205114, -0.39589775015635964, 0.08240505946031895]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: contact_events, feedback_gain: 1.0,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 8922514844421172322}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: -1.7101634800213263, distance: 8.138216631722393, energy: 5658.272073357692, generation: 1, seed: 8922514844421172322}
