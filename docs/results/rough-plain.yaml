# Rough terrain without feedback: the never-stall fitness on rough ground (bumps up to 1.0,
# about 8 long)
fitness: {seconds: 60.0, windows: 3}
world: {terrain: rough, rough_amplitude: 1.0, rough_wavelength: 8.0}
