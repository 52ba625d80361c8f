format: creepture-genome/2
segments: 4
weights:
- [0, -1, 0, -1, -1, 1, -1, 0]
- [0, 1, 1, 0, -1, 0, 0, 1]
- [0, 0, -1, -1, 1, -1, 0, -1]
- [1, -1, -1, -1, 1, 1, -1, 0]
- [-1, -1, 0, 0, 1, 1, -1, 0]
- [1, 1, 0, 0, -1, -1, 1, 0]
- [-1, 1, 0, -1, -1, -1, 0, 1]
- [1, 0, 0, 1, -1, 1, 1, 1]
initial_state:
- [0.09743730723603905, -0.36508740056131583, -0.0333973793739859, 0.9573655974583815]
- [0.21580237613314743, -0.4834276510361719, 0.71481758603298, -0.23791923446554203]
- [-0.46117826060968903, 0.8548842505700152, 0.9135915742480911, -0.33156808273568417]
- [0.9969333301500918, -0.580526325308876, -0.8977394469691661, -0.9714319908386577]
- [-0.6630125135804459, 0.410357567764062, -0.24242831325510145, -0.5579178192223452]
- [0.10047438252110355, -0.06636726089129928, 0.3190349222741514, -0.7753233154632148]
- [0.26720183542724296, -0.7221735002459381, 0.9468059064356605, 0.34632379671226454]
- [-0.49908945221368295, -0.1626265710887679, -0.007098305373646774, -0.7019162717476308]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 9001}
  body: {engine: pymunk, segments: 4, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0,
    drive: speed, servo_gain: 10.0, servo_span: 150.0, damage: ''}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0, terrain_draw: fixed, numerics: portable}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: '', jitters: 0, jitter: 1.0e-09, jitter_quantile: 0.0}
  search: {algorithm: ga, descriptor_x: front_duty, descriptor_y: back_duty, cells_x: 10, cells_y: 10, batch: 100, emitter: crossover,
    tournament: 4, initial: 100, qd_offset: -100.0, emitters: 5, patience: 1, learning_rate: 0.1, sigma: 0.3, cma_population: 0,
    restart: none}
  genome: {encoding: direct, wave_states: alternate, switch_after: 0}
result: {fitness: 35.37236780530175, distance: 37.84745976113967, energy: 1980.0735646703363, generation: 147, seed: 9001,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
