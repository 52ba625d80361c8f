"""The run machinery: evaluation across processes or a Dask cluster (``evaluation``,
``cluster``), a run and its directory (``run``, ``rundir``: checkpoints, one writer,
all-or-nothing commits), the record of settings changed mid-run (``changes``), clean stops
(``lifecycle``), the progress bar (``progress``) and the lab's background run, steered by
commands and watched by events (``runner``).

It imports the model and the search; nothing of the workflows or the faces.
"""
