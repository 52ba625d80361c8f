# Steps pilot: steps-none.yaml with the fourth rough round's feedback, contact events
# (k = 0.3, tau_f = 0.1 s) with the gain evolved per CPG (k w_ii: +k, -k or none)
fitness: {seconds: 60.0, windows: 3}
world: {terrain: steps, stair_height: 1.5, stair_spacing: 10.0}
cpg: {m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3, feedback_tau: 0.1,
      feedback_gains: evolved}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
