# The original program with what its main program shipped with: 70 elites and a 1900-tick
# fitness window (31.7 s). Otherwise the `original` preset.
cpg:
  m1: 720.0
  m2: 720.0
body:
  first_beam_friction: 0.2
ga:
  elites: 70
  crossover: original
  mutation: original
  mutation_rate: 0.01
  mutation_range: 0.01
  state_grid: 0.001
fitness:
  seconds: 31.666666666666668   # 1900 ticks of 1/60 s
