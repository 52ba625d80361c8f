"""The search: what proposes genomes and learns from their fitness, behind one ask/tell
interface (``interface.Search``, built by ``interface.make_search``).

It owns the paper's genetic algorithm (``ga``), MAP-Elites on pyribs (``mapelites``) and
the repertoire a MAP-Elites run leaves (``repertoire``). A search never evaluates: a run
asks it for genomes, evaluates them, and tells it their fitness.

It imports the model only: nothing of the run machinery, the workflows or the faces.
"""
