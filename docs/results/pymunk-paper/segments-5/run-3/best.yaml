format: creepture-genome/2
segments: 5
weights:
- [0, 0, 0, 0, 0, 0, 0, 0, 1, -1]
- [0, 1, 1, 1, 1, -1, 1, 1, -1, -1]
- [0, 1, 0, 1, 1, 1, 0, 1, -1, 1]
- [0, 1, 0, 1, 1, 0, 1, 1, 1, -1]
- [1, 0, 0, 1, 1, -1, 1, -1, 0, -1]
- [1, 0, -1, -1, 1, -1, 0, -1, -1, -1]
- [-1, 1, 1, 0, -1, -1, 0, 1, 0, 0]
- [1, -1, 1, 0, -1, -1, 0, -1, 0, 0]
- [1, -1, 0, 0, 0, 0, 0, -1, -1, 0]
- [1, 0, 0, -1, -1, 0, 0, -1, -1, 1]
initial_state:
- [-0.5478094632942603, -0.056967680641346885, 0.8481525381424244, 0.3800576443073259]
- [0.8425930447112137, 0.04539618333519124, 0.6005793858694386, -0.4752101545182701]
- [0.28890070841147675, 0.01646174019690398, -0.4237986470573018, -0.8457819167447418]
- [0.8817959979952332, 0.3129449367043576, -0.01940146055377832, 0.6574832673797757]
- [0.5337341158483595, 0.06629814840606874, 0.6506429600793584, 0.4918572731139747]
- [0.14313513127831423, -0.45122219429319677, -0.7457305090497932, -0.02209138219583774]
- [0.4538523188773542, -0.0772085713598496, -0.7163829711795615, -0.04473834699148741]
- [0.6057237235447365, -0.465133256220867, -0.6030180428669563, -0.9322282357920796]
- [-0.27022545725265434, 0.5131464481962533, -0.11234798754708453, 0.7455175375340652]
- [-0.8305219320133866, -0.14772112398844245, -0.248611521216749, 0.7880569550150576]
config:
  cpg: {tau: 0.6, tau_prime: 0.6, beta: 5.5, w0: 2.0, ue: 1.0, m1: 700.0, m2: 700.0, feedback: none, feedback_gain: 0.1, feedback_tau: 0.1}
  ga: {population: 100, generations: 150, elites: 30, crossover_rate: 0.7, mutation_rate: 0.05, mutation_range: 0.01, crossover: npoint,
    points: 2, mutation: paper, state_grid: 0.0, seed: 4214997198930246686}
  body: {engine: pymunk, segments: 5, beam_width: 4.0, beam_height: 2.0, radius: 2.0, joint_inset: 0.25, joint_offset: 1.0,
    circle_spacing: 3.25, pitch: 11.5, joint_limit: 90.0, motor_torque: 500.0, friction: 1.0, first_beam_friction: 1.0, density: 1.0}
  world: {gravity: -9.8, step: 0.016666666666666666, iterations: 8, position_iterations: 3, ground_friction: 1.0, ground_half_length: 1500.0,
    terrain: flat, slope_angle: 5.0, stair_height: 0.5, stair_spacing: 10.0, rough_amplitude: 1.0, rough_wavelength: 8.0,
    terrain_seed: 0}
  fitness: {seconds: 20.0, gamma: 0.01, distance: head, energy: drive, windows: 1, window: fixed, min_seconds: 20.0, scale: 1.0,
    measure: eq6, plugin: ''}
result: {fitness: 32.72643115571871, distance: 34.9880437562173, energy: 2261.6126004985977, generation: 136, seed: 4214997198930246686}
