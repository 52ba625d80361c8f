# Steps pilot (issue 10, after the rough-ground rounds): ground a blind rhythm cannot cross
# easily, steps 1.5 high (three quarters of a circle's radius) every 10; the rough rounds'
# setup otherwise (Box2D, `original`, 60 s worst of 3 parts); feedback: none
fitness: {seconds: 60.0, windows: 3}
world: {terrain: steps, stair_height: 1.5, stair_spacing: 10.0}
cpg: {m1: 720.0, m2: 720.0}
body: {engine: box2d, first_beam_friction: 0.2}
ga: {crossover: original, mutation: original, mutation_rate: 0.01, mutation_range: 0.01,
     state_grid: 0.001}
