"""The model: the Creepture as model.md specifies it, config and genome in, trajectory and
fitness out.

It owns the typed config (``config``, validated from YAML in one place, with the bundled
``presets``), the genome and its file (``genome``), the Matsuoka CPG network (``cpg``) and
its sensory feedback (``feedback``), the body and the ground behind one protocol for both
physics engines (``physics``), body damage (``damage``), one evaluation of a batch of
genomes (``simulation``), the fitness and the custom fitness measures (``fitness``,
``measures``), the behaviour descriptors (``descriptors``) and safe YAML (``yamlio``).

It imports nothing of the search, the run machinery, the workflows or the faces.
"""
