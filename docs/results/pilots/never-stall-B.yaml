# Pilot B: a random window per generation, 20-60 s, cut in 3 parts
fitness: {window: random, min_seconds: 20.0, seconds: 60.0, windows: 3}
