# The settings the original code's main program shipped with (model.md): 70 elites and a
# 1900-tick (31.7 s) fitness window. Everything else is the paper's Table 1 and Table 2.
ga:
  elites: 70
fitness:
  seconds: 31.666666666666668
