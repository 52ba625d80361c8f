# Pilot Y: X with the paper's crossover (two-point, rate 0.7) for the original's (each gene
# from the elite with probability 2/3): in X's 2-segment runs the weights still settle by
# generation 60-120 (diversity 0.54 at generation 10, 0.01-0.07 by 150), children being two
# thirds elite; a two-point child is half on average, and 30 % are not crossed at all
fitness: {seconds: 120.0, windows: 4}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2, drive: servo, servo_gain: 10.0,
       servo_span: 150.0}
ga: {crossover: npoint, points: 2, crossover_rate: 0.7, mutation: paper, mutation_rate: 0.05,
     mutation_range: 0.1, state_grid: 0.001}
