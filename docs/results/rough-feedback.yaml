# Rough ground with feedback: rough-plain.yaml plus contact events (touch-down and lift-off
# pulses, k = 0.3, tau_f = 0.1 s), the pilots' choice (docs/notebook.md): of the three forms
# it lost least on rough ground the gaits had not seen
fitness: {seconds: 60.0, windows: 3}
world: {terrain: rough, rough_amplitude: 1.0, rough_wavelength: 8.0}
cpg: {m1: 720.0, m2: 720.0, feedback: contact_events, feedback_gain: 0.3, feedback_tau: 0.1}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
