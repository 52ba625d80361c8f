# Gaits evolved uphill: the never-stall fitness on a 5 degree slope (for the robustness table)
fitness: {seconds: 60.0, windows: 3}
world: {terrain: slope, slope_angle: 5.0}
