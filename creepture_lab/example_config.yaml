# Creepture Lab configuration: every value below is the default (the paper's, or the original
# implementation's where the paper is silent). Leave out any key to keep its default.
# Load with: creepture-lab evolve --config this.yaml --out runs/mine

cpg:                    # Table 1: Matsuoka CPG constants (one CPG per joint)
  tau: 0.6              # time constant tau of u1, u2 (s)
  tau_prime: 0.6        # time constant tau' of v1, v2, the adaptation (s)
  beta: 5.5             # adaptation strength beta
  w0: 2.0               # mutual inhibition w0 between a CPG's extensor and flexor
  ue: 1.0               # tonic input ue
  m1: 700.0             # output gain of y1: Output = -m1*y1 + m2*y2 (rad/s of motor speed)
  m2: 700.0             # output gain of y2
  feedback: none        # beyond the paper, sensory feedback into each joint's CPG (+k f
                        # into the extensor, -k f into the flexor): none (the paper),
                        # contact (a level while the joint's circle touches the ground),
                        # contact_events (decaying pulses at touch-down and lift-off),
                        # joint_angle (the angle less its slow average), joint_position
                        # (the angle), contact_reset (a touch-down moves the CPG's state
                        # k of the way to its genome's start: a phase reset)
  feedback_gain: 0.1    # k, the feedback's gain (steady contact stops a lone CPG for k
                        # above about 0.3; |k| <= 1 for contact_reset)
  feedback_gains: shared  # shared (every CPG k), evolved (CPG i gets k * w_ii, its
                        # genome's self-weight: +k, -k or none, chosen by evolution) or
                        # evolved_from_zero (the same, every w_ii 0 at the start)
  feedback_tau: 0.1     # tau_f (s): decay of a contact event's pulse, or the averaging
                        # time of joint_angle's washout

ga:                     # Table 2: the genetic algorithm
  population: 100       # individuals per generation
  generations: 150      # generations to run
  elites: 30            # best individuals kept unchanged (and not re-evaluated)
  crossover_rate: 0.7   # probability that a non-elite is crossed with a random elite
  mutation_rate: 0.05   # per-gene mutation probability
  mutation_range: 0.01  # a state gene moves by a uniform step in +-this, clipped to [-1, 1]
  crossover: npoint     # npoint (the paper), uniform (a coin per gene) or original (every
                        # gene copied from the elite with the original's coin: 2/3 at 0.7)
  points: 2             # cut points of the N-point crossover
  mutation: paper       # paper (a state moves by +-mutation_range) or original
                        # (x + s * mutation_range * x, a random sign s: +-1 % of its value)
  state_grid: 0.0       # initial states on this grid (0: continuous; the original: 0.001)
  seed: 0               # seed of the GA's random generator: same seed, same run
  elite_fitness: latest # an elite scored again (fitness.jitter_draw, window or terrain_draw
                        # random): latest, its new score; worst, the worst of all its
                        # scores (a lucky draw does not keep it an elite, or the best)

body:                   # the creature as the original program built it (model.md)
  engine: pymunk        # physics engine: pymunk, or box2d (the original's; pip extra [box2d])
  segments: 4           # modules in the chain; 2 CPGs (joints) each
  beam_width: 4.0       # beam box width B
  beam_height: 2.0      # beam box height
  radius: 2.0           # circle radius R
  joint_inset: 0.25     # the beam's joint anchor in from its end (at +-1.75)
  joint_offset: 1.0     # the circle's joint anchor J from its centre
  circle_spacing: 3.25  # beam centre to circle centre at the start, before the original's
                        # truncation to integers (so +3 and -3 or -4: small joint gaps)
  pitch: 11.5           # beam to beam at the start, before truncation (0, 11, 22, ...)
  joint_limit: 90.0     # joint limit, +- degrees
  motor_torque: 500.0   # motor maximum torque
  friction: 1.0         # friction of the creature's parts (mixed as sqrt(f1 * f2))
  first_beam_friction: 1.0  # the tail's beam (the original left it at Box2D's 0.2)
  density: 1.0          # density of every shape
  drive: speed          # speed: motor speed = Output_i (the paper's); servo (beyond the
                        # paper): target theta* = limit tanh(Output_i / servo_span), and
                        # motor speed = servo_gain (theta* - theta), which undoes a drift
  servo_gain: 10.0      # servo: motor speed per radian off the target (1/s)
  servo_span: 150.0     # servo: the Output_i at which the target is 76 % of the limit
  damage: ""            # damage (beyond the paper): dead:J (no torque), stuck:J or stuck:J@DEG
                        # (seized), lost:S (a segment's motors), comma-separated, from 1

world:                  # the world it lives in
  gravity: -9.8         # gravity along y
  step: 0.016666666666666666  # physics and CPG time step dt (1/60 s)
  iterations: 8         # solver velocity iterations per step (Box2D's 8, as the original)
  position_iterations: 3  # Box2D's position iterations (pymunk: joint passes at the start)
  ground_friction: 1.0  # friction of the ground
  ground_half_length: 1500.0  # the ground spans x in +-this
  terrain: flat         # the ground ahead of and behind the starting pad: flat, slope,
                        # steps or rough (beyond the paper)
  slope_angle: 5.0      # slope: its angle (degrees, + is uphill)
  stair_height: 0.5     # steps: height of each step (+ is up)
  stair_spacing: 10.0   # steps: run of each step
  rough_amplitude: 1.0  # rough: height of its highest bump
  rough_wavelength: 8.0  # rough: typical bump length
  terrain_seed: 0       # rough: seed of its bumps
  terrain_draw: fixed   # fixed (evolve on terrain_seed) or random (each generation draws
                        # its terrain seed, the same for all its members)
  numerics: portable    # portable: the same bits on every machine (docs/numerics.md);
                        # native: numpy's, BLAS's and libm's as the CPU picks them

fitness:                # eq. 6: fitness = distance - gamma * energy / num
  seconds: 20.0         # evaluation window (simulated seconds)
  gamma: 0.01           # energy penalty gamma
  distance: head        # head (the head circle, as the original) or com (centre of mass)
  energy: drive         # drive (sum of |y2 - y1|, as the original) or mechanical (|torque*speed|*dt)
  windows: 1            # split the window in this many parts; fitness = parts x the worst
                        # part's eq. 6, so a gait that stalls scores low (1: the paper)
  window: fixed         # fixed (the paper) or random: each generation draws its window
                        # in [min_seconds, seconds], the same for all its members
  min_seconds: 20.0     # the shortest random window (s)
  scale: 1.0            # factor on the fitness (a random window's generation sets it to
                        # seconds / its window, so generations compare)
  measure: eq6          # eq6 (the paper's), or a measure registered with
                        # creepture_lab.register_fitness
  plugin: ""            # module that registers that measure, imported wherever it is
                        # evaluated (workers and cluster too); empty: none
  jitters: 0            # robust fitness (docs/numerics.md): also evaluate this many copies
                        # with initial states moved by up to jitter; 0: off (the paper)
  jitter: 1.0e-09       # how far each initial state of a copy moves (uniform in +-jitter)
  jitter_quantile: 0.0  # the quantile of the copies' fitnesses that scores it (0: the worst)
  jitter_draw: fixed    # fixed: a genome's copies come from its own bits (and jitter_seed),
                        # the same every generation; random (the GA): each generation draws
                        # a jitter_seed, so the copies change and the elites are scored again
  jitter_seed: 0        # mixed into the copies' draw (0: the genome's bits alone)
  jitters_from: 0       # the first generation scored with the copies; the earlier ones
                        # are scored plain (0 or 1: every generation)

search:                 # the search (docs/qd.md): the GA above, or MAP-Elites, a map of gaits
  algorithm: ga         # ga (the paper's) or map-elites (the best genome of every cell of a
                        # grid over two behaviour descriptors; pip extra [qd]); map-elites
                        # mutates as ga.mutation says and takes ga.seed and ga.generations;
                        # or random (random sampling, the baseline: ga.elites kept, the
                        # rest of each generation drawn afresh); or cma-es (CMA-ES with
                        # margin for the ternary weights; takes ga.seed, ga.state_grid and
                        # ga.generations, each generation cma_population genomes)
  descriptor_x: front_duty  # the grid's first axis: front_duty, back_duty (fraction of the
                        # time the front or back half's circles touch the ground), frequency
                        # (the joints' dominant frequency), height (of the beams), swing (of
                        # the joints); each normalised to [0, 1]
  descriptor_y: back_duty  # the grid's second axis (another of the same list)
  cells_x: 10           # cells along the first axis
  cells_y: 10           # cells along the second axis
  batch: 100            # children of elites evaluated per generation, after the first
  emitter: crossover    # how a child is made: crossover (two elites crossed as
                        # ga.crossover says, then mutated as ga.mutation says) or mutation
                        # (a mutant of one elite) or cma-mae (CMA-ES instances that rank
                        # their genomes by how far each beats its cell's threshold; Fontaine
                        # and Nikolaidis 2023); a search section listing the keys above and
                        # below but not this one was written before it existed: mutation
  tournament: 4         # each parent is the fittest of this many elites drawn uniformly
                        # (1: uniform choice; with the emitter, 1 when missing as above)
  initial: 100          # random genomes evaluated in the first generation
  qd_offset: -100.0     # QD score = sum over filled cells of (fitness - qd_offset)
                        # (and cma-mae's first threshold of every cell)
  emitters: 5           # cma-mae: CMA-ES instances sharing each generation's batch
  patience: 1           # cma-mae: an instance improving no cell for this many generations
                        # in a row starts again at another elite
  fitness_emitters: 0   # cma-mae: this many of the instances rank by fitness (CMA-ME's
                        # optimizing emitters), restarting only when converged
  learning_rate: 0.1    # cma-mae: alpha, how far a cell's threshold moves towards a genome
                        # that beats it (1: every threshold is its elite, as CMA-ME ranks;
                        # 0.1: the pilot's choice, docs/notebook.md)
  sigma: 0.3            # cma-es and cma-mae: the initial step size (every gene lies
                        # in [-1, 1])
  cma_population: 0     # cma-es: genomes a generation; 0: its default, 4 + 3 ln(genes)
                        # (17 at 4 segments; give at least 2 x workers on a cluster)
  restart: none         # cma-es, when the distribution stalls (no better genome for
                        # stall_generations): none, random (a new one at a random
                        # genome) or best (at the run's best)
  stall_generations: 0  # cma-es restarts: generations with no better genome before a
                        # distribution has stalled (0: 10 + 30 genes / population)

genome:                 # what the search evolves (docs/config.md)
  encoding: direct      # direct: every weight and state (the paper; 32 genes at 2 segments,
                        # 96 at 4); wave: a 2-segment genome copied along the body (32
                        # genes at any length; grows with replay --segments N)
  wave_states: alternate  # wave: each segment's initial states from the 2-segment genome's
                        # a (its first segment's) and b: alternate, a, b, a, b, ...; linear,
                        # from a at the tail to b at the head (docs/notebook.md, issue 34)
  switch_after: 0       # wave, with the ga or cma-es: after this many generations the search
                        # goes on with direct genes, the GA's population expanded, CMA-ES'
                        # mean at the wave best (HybrID); 0: never
  switch_from: population  # switch_after: the direct GA starts from the whole wave
                        # population (population), or from fresh random genomes with the
                        # wave best as member 0 (best)
  switch_patience: 0    # switch_after: switch sooner, once the wave best has not improved
                        # for this many generations; 0: at switch_after only
  switch_sigma: 0.0     # switch_after with cma-es: the direct CMA-ES' initial step around
                        # the wave best; 0: search.sigma
