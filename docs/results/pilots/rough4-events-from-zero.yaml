# Rough-terrain pilot, fourth round: the second round's events (k = 0.3, tau_f = 0.1 s) with
# the gain's sign evolved per CPG (cpg.feedback_gains: evolved, CPG i gets k w_ii: +k, -k
# or no feedback), every w_ii 0 at the start (evolved_from_zero): the first generation is
# the run without feedback, and a reflex appears only where a mutation bringing it is kept
fitness: {seconds: 60.0, windows: 3}
world: {terrain: rough, rough_amplitude: 1.0, rough_wavelength: 8.0}
cpg: {m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3, feedback_tau: 0.1,
      feedback_gains: evolved_from_zero}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
