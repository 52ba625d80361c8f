# Pilot A: a fixed 60 s window cut in 3 parts (fitness = 3 x the worst part's eq. 6)
fitness: {seconds: 60.0, windows: 3}
