format: creepture-genome/2
segments: 4
weights:
- [-1, 0, -1, -1, -1, 0, 0, 0]
- [-1, -1, -1, 1, -1, 1, 0, -1]
- [1, 0, 1, 1, 1, -1, -1, 0]
- [1, -1, 0, 0, 0, 1, -1, -1]
- [0, 0, -1, -1, -1, 0, -1, 1]
- [-1, 0, -1, -1, 1, 0, 1, -1]
- [-1, 1, 1, 1, 0, 1, -1, -1]
- [-1, 0, -1, -1, -1, 0, 0, 1]
initial_state:
- [-0.1034061123431707, 0.91, -0.2801461843188838, -0.095]
- [-0.9446211182462058, -0.9659752066115128, -0.076, -0.8538243363200214]
- [-0.006710672634331144, -0.06, 0.46651347970853535, 0.8275572719910355]
- [-0.113, -0.7126058316793819, -0.8597295552531522, -0.16789815719506157]
- [0.0033440220049792274, 0.29898614314064165, -0.942, 0.126]
- [0.781, 0.6846864053034746, -0.6751914328465132, -0.6830037753817587]
- [0.7311610968240023, -0.001100111117127045, 0.277, 0.631]
- [-0.04828803150533744, 0.4565000967582567, -0.944, -0.197]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 720.0, m2: 720.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 60, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.1, crossover: original,
    points: 2, mutation: paper, state_grid: 0.001, seed: 560139479038078612}
  body: {engine: box2d, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 0.2, density: 1.0,
    drive: servo, servo_gain: 10.0, servo_span: 150.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: rough, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 3, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 79.01436606232475, distance: 102.77150344848633, energy: 5367.246926779315, generation: 55, seed: 560139479038078612}
