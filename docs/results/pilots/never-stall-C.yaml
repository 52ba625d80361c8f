# Pilot C: a random window per generation, 30-90 s, cut in 3 parts
fitness: {window: random, min_seconds: 30.0, seconds: 90.0, windows: 3}
