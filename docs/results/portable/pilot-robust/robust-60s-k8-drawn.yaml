# The `original` preset with a pilot fitness of issue 35 (pilot.sh here; round 4 with twice
# the copies: the worst of 8 over 60 s, drawn anew each generation, the elites scored again).
cpg:
  m1: 720.0                 # the motors' gain in the code (Table 1 says 700)
  m2: 720.0
body:
  first_beam_friction: 0.2  # the tail's beam kept Box2D's default friction
ga:
  crossover: original       # each gene copied from the elite with probability 2/3
  mutation: original        # a state moves by +-1 % of its own value
  mutation_rate: 0.01       # the code used Table 2's 0.01 as the per-gene probability
  mutation_range: 0.01
  state_grid: 0.001         # initial states on a grid of 1/1000
fitness:
  seconds: 60.0            # the window the spread is measured on
  jitters: 7               # the worst of the genome and 7 copies jittered by up to 1e-9 (K = 8)
  jitter: 1.0e-09
  jitter_draw: random      # new copies each generation: no genome meets the same ones twice
