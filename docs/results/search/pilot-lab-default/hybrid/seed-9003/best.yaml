format: creepture-genome/2
segments: 4
weights:
- [0, -1, -1, 1, 0, 1, 0, 0]
- [-1, 0, 1, -1, 0, 0, 0, 1]
- [-1, -1, -1, 1, -1, 0, 1, 0]
- [1, -1, 0, 0, -1, 1, 0, 0]
- [0, 0, -1, -1, -1, 1, 0, 0]
- [0, 1, -1, -1, -1, 1, 0, -1]
- [0, 0, 1, 0, 0, 0, 1, 0]
- [1, 0, 0, 0, 0, 0, -1, 1]
initial_state:
- [0.13308947018554412, 0.10405766845597042, -0.5027317253607768, -0.947856589279673]
- [0.4625695801152787, -0.028700932783862543, 0.2622312765047559, -0.3464795029286341]
- [-0.030700048373527244, -0.9447912955792408, 0.46153071322655687, 0.09159884648732874]
- [0.6960026931528035, -0.37541792352331504, -0.23299257575772025, -0.19825419897123542]
- [0.17603539413789937, -0.8915324593691389, -0.03045704265771174, -0.8430746472593471]
- [0.4625695801152787, -0.03610482853067798, 0.2656833784254161, -0.3540970573962137]
- [-0.014564693373859525, -0.9520594315501691, 0.08310138124033296, 0.7930690280304027]
- [-0.8611728855924312, -0.13550565679548832, -0.2253964412441901, -0.09509569678244756]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_gains: shared,
    feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 9003}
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
  genome: {encoding: wave, wave_states: alternate, switch_after: 30}
result: {fitness: 47.11793918795692, distance: 49.47775562120167, energy: 1887.853146595805, generation: 111, seed: 9003,
  stretch: 1}
machine: {cpu: AMD EPYC, arch: x86_64, system: Linux, libc: glibc 2.36, libm: pinned, python: 3.11.7, numpy: 2.4.6}
