# Gaits evolved uphill (for the robustness table): rough-plain.yaml's setup on a 5 degree
# slope instead of rough ground
fitness: {seconds: 60.0, windows: 3}
world: {terrain: slope, slope_angle: 5.0}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
