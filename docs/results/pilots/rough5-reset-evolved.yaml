# Rough-terrain pilot, fifth round: a phase reset (cpg.feedback: contact_reset) instead of
# an input: at each touch-down of joint i's circle CPG i's state is set (k = 1) to its
# genome's starting state, or with w_ii = -1 to that state's opposite phase; the gain
# evolved per CPG (k w_ii), on the second round's setup and seeds (paired with its none)
fitness: {seconds: 60.0, windows: 3}
world: {terrain: rough, rough_amplitude: 1.0, rough_wavelength: 8.0}
cpg: {m1: 720.0, m2: 720.0, feedback: contact_reset, feedback_gain: 1.0,
      feedback_gains: evolved}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
