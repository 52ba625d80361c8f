"""The browser lab (viser): controls, live charts and 3D playback over the engine."""
