format: creepture-genome/1
segments: 2
weights:
- [-1, 1, -1, 1]
- [-1, -1, -1, 1]
- [-1, 0, -1, -1]
- [1, 1, 1, 0]
initial_state:
- [-0.05740826501839314, -0.4609944667679158, -0.292613446574053, 0.07957542202768098]
- [-0.831047977200339, 0.6380591910279074, -0.8184702651647466, 0.36619202402247547]
- [0.18883669483063592, -0.4567235510250325, -0.049845015579133234, 0.9348199620365102]
- [-0.7377835925325811, 0.7893011875956906, 0.7128373857834488, -0.3194287547494085]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 290143582464564963}
  body: {segments: 2, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 60.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 122.7371924781216, distance: 129.85725063797403, energy: 2848.0232639409746, generation: 139, seed: 290143582464564963}
