"""A one-line progress display on stderr: redrawn in place on a terminal, a line per
generation otherwise (logs, CI)."""

from __future__ import annotations

import math
import sys
import time
from typing import TextIO

from .run import GenerationStats


class ProgressBar:
    """Progress of a run on a stream: ``begin(generation)``, ``update(done, total)`` as
    evaluations finish, ``end(stats, evaluated)`` with the generation's line."""

    def __init__(self, generations: int, stream: TextIO = sys.stderr, width: int = 24) -> None:
        self.generations = generations
        self.stream = stream
        self.width = width
        self.tty = stream.isatty()
        self._start = time.perf_counter()
        self._generation = 0
        self._best = float("nan")

    def begin(self, generation: int) -> None:
        self._generation = generation
        self._start = time.perf_counter()

    def update(self, done: int, total: int) -> None:
        """Called as evaluations finish within a generation."""
        if not self.tty:
            return
        rate = done / max(time.perf_counter() - self._start, 1e-9)
        filled = int(self.width * done / max(total, 1))
        bar = "#" * filled + "." * (self.width - filled)
        self.stream.write(f"\rgen {self._generation}/{self.generations} [{bar}] "
                          f"best {self._best:.2f}  {rate:.0f} evals/s ")
        self.stream.flush()

    def end(self, stats: GenerationStats, evaluated: int) -> None:
        self._best = stats.best_fitness
        rate = evaluated / max(time.perf_counter() - self._start, 1e-9)
        line = (f"gen {stats.generation}/{self.generations}  best {stats.best_fitness:.3f}  "
                f"distance {stats.best_distance:.2f}  mean {stats.mean_fitness:.3f}  "
                f"{rate:.0f} evals/s")
        if not math.isnan(stats.coverage):  # a map-elites run's map
            line += f"  coverage {stats.coverage:.0%}  QD {stats.qd_score:.1f}"
        self.stream.write(("\r" + line + " " * 10 + "\n") if self.tty else line + "\n")
        self.stream.flush()
