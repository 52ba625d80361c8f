"""Workflows: what a user runs end to end on top of runs and searches: the paper's
experiment (``experiment``), the benchmark (``bench``), a gait drawn as an animation
(``render``) and recovery from damage with a repertoire (``adapt``).

They import the model, the search and the run machinery; nothing of the faces.
"""
