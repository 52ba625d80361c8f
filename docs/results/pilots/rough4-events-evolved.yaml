# Rough-terrain pilot, fourth round: the second round's events (k = 0.3, tau_f = 0.1 s) with
# the gain's sign evolved per CPG (cpg.feedback_gains: evolved, CPG i gets k w_ii: +k, -k
# or no feedback), so evolution can keep feedback only where it helps
fitness: {seconds: 60.0, windows: 3}
world: {terrain: rough, rough_amplitude: 1.0, rough_wavelength: 8.0}
cpg: {m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3, feedback_tau: 0.1,
      feedback_gains: evolved}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
