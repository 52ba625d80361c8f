format: creepture-genome/1
segments: 3
weights:
- [0, 0, 0, 1, 1, -1]
- [-1, 1, 1, 0, -1, -1]
- [1, 0, 1, 1, -1, 1]
- [0, -1, -1, 0, 1, 1]
- [1, 1, -1, -1, -1, -1]
- [0, 0, 1, 1, 1, -1]
initial_state:
- [0.3795009631958368, -0.5366436232132952, -0.928167463492197, -0.7720649951774995]
- [-0.8528369868252543, 0.4473828942835578, 0.9383578348032573, 0.7319372364268338]
- [0.8615635606104723, -0.7610320184669876, 0.09100348101671162, 0.4451762345847739]
- [0.8785642588927052, -0.9360898427878079, 0.24978251336929544, 0.10722870723354533]
- [-0.21589238391967885, 0.8213698450116921, 0.7436239912669528, 0.12512206475104393]
- [0.9345437240573992, -0.6345788148624085, -0.46598645697237845, -0.7723159886340691]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 1.0}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, seed: 1146155497846456982}
  body: {segments: 3, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0, joint_limit: 90.0,
    motor_torque: 500.0, friction: 1.0, density: 1.0, gravity: -9.8, step: 0.016666666666666666, iterations: 10, ground_half_length: 1500.0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1}
result: {fitness: 56.5148049909554, distance: 59.039584730519096, energy: 1514.8678437382177, generation: 127, seed: 1146155497846456982}
