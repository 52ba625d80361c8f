"""Best fitness against evaluations for groups of runs (``creepture-lab compare``), so that
searches with different population sizes compare: each group's median and interquartile
range of the best fitness found within N evaluations.

A group is a directory of run directories (``runs/cma-es``: its ``seed-*``), or one run, or
``NAME=PATH,PATH...``."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ConfigError
from ..runs.run import read_history
from .experiment import save_figure


def values_at(counts: np.ndarray, values: np.ndarray, at: np.ndarray) -> np.ndarray:
    """A run's per-generation ``values`` at evaluation counts ``at``: the value of the last
    generation whose cumulative ``counts`` is within each (nan before the first generation
    ended and beyond the last: the run did not get there)."""
    index = np.searchsorted(counts, at, side="right") - 1
    reached = (index >= 0) & (at <= counts[-1])
    return np.where(reached, values[np.maximum(index, 0)], np.nan)


@dataclass(frozen=True)
class Curve:
    """One run: the best fitness found so far after each generation's evaluations."""

    path: Path
    evaluations: np.ndarray
    best: np.ndarray

    @classmethod
    def read(cls, path: Path) -> Curve:
        rows = read_history(path / "history.csv")
        if not rows:
            raise ConfigError(f"{path} has no generation in its history.csv")
        best = np.maximum.accumulate([r.best_fitness for r in rows])
        return cls(path, np.array([r.evaluations for r in rows]), best)

    def at(self, evaluations: np.ndarray) -> np.ndarray:
        """The best within each count of evaluations (``values_at``)."""
        return values_at(self.evaluations, self.best, evaluations)


@dataclass(frozen=True)
class Group:
    name: str
    curves: tuple[Curve, ...]

    def quantiles(self, evaluations: np.ndarray) -> np.ndarray:
        """(3, len(evaluations)): the 25th, 50th and 75th percentiles over the runs (nan
        where a run did not get so far)."""
        values = np.stack([c.at(evaluations) for c in self.curves])
        return np.percentile(values, [25, 50, 75], axis=0)

    @property
    def evaluations(self) -> int:
        """The evaluations every run of the group has reached."""
        return int(min(c.evaluations[-1] for c in self.curves))


def _runs_in(path: Path) -> list[Path]:
    if (path / "history.csv").is_file():
        return [path]
    if not path.is_dir():
        raise ConfigError(f"{path} is not a run directory or a directory of runs")
    runs = sorted(p for p in path.iterdir() if (p / "history.csv").is_file())
    if not runs:
        raise ConfigError(f"{path} holds no run directory (none has a history.csv)")
    return runs


def read_groups(specs: Sequence[str]) -> list[Group]:
    """The groups ``compare`` is given: ``PATH`` or ``NAME=PATH,PATH...``."""
    groups = []
    for spec in specs:
        name, _, paths = spec.rpartition("=") if "=" in spec else ("", "", spec)
        runs = [run for p in paths.split(",") if p for run in _runs_in(Path(p))]
        if not runs:
            raise ConfigError(f"{spec!r} names no run")
        groups.append(Group(name or Path(paths.split(",")[0]).name,
                            tuple(Curve.read(r) for r in runs)))
    return groups


def table_of_groups(groups: Sequence[Group], marks: Sequence[int]) -> str:
    """A Markdown table: each group's median [IQR] best fitness at the marks."""
    head = "| search | runs | " + " | ".join(f"{m:,} evals" for m in marks) + " |"
    lines = [head, "|" + "---|" * (len(marks) + 2)]
    for g in groups:
        q = g.quantiles(np.array(marks))
        cells = ["–" if math.isnan(q[1, i]) else f"{q[1, i]:.1f} [{q[0, i]:.1f}, {q[2, i]:.1f}]"
                 for i in range(len(marks))]
        lines.append(f"| {g.name} | {len(g.curves)} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot_groups(groups: Sequence[Group], path: Path, title: str = "") -> None:
    """The figure: median and interquartile band of each group against evaluations."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise ConfigError("compare --out draws with matplotlib: pip install "
                          "'creepture-lab[plot]'") from None
    end = max(g.evaluations for g in groups)
    grid = np.linspace(1, end, 400)
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    for k, g in enumerate(groups):
        q = g.quantiles(grid)
        ax.plot(grid, q[1], color=f"C{k}", label=f"{g.name} ({len(g.curves)} runs)")
        ax.fill_between(grid, q[0], q[2], color=f"C{k}", alpha=0.2, linewidth=0)
    ax.set_xlabel("evaluations")
    ax.set_ylabel("best fitness (median, interquartile range)")
    if title:
        ax.set_title(title, fontsize=10)
    save_figure(fig, ax, path)
