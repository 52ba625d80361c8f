"""A run's settings on the record: every applied change (``changes.jsonl``) and the best
genome of each stretch of settings (``bests/stretch-N.yaml``).

A *stretch* is a run of generations under the same settings: the run's first settings are
stretch 1, and each applied change starts the next one. History rows carry the stretch they
ran under, each change the stretch it starts, and ``best.yaml`` the stretch its genome is the
best of, so a drop in fitness can be lined up with the change that caused it, and a genome
found under earlier settings is never lost when they change.
"""

from __future__ import annotations

import contextlib
import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from ..model.config import LabConfig

CHANGES_FILE = "changes.jsonl"
BESTS_DIR = "bests"
SOURCES = ("lab", "cli", "resume")  # where a change came from
# The run's length, not its search: a change of it alone is recorded but starts no stretch
# (an extended or resumed-for-longer run goes on as the same stretch).
LENGTH_KEYS = frozenset({"ga.generations"})


@dataclass(frozen=True)
class Change:
    """One setting changed: in force from ``generation`` (the first generation evaluated
    under ``new``), which starts ``stretch``."""

    generation: int
    key: str
    old: Any
    new: Any
    source: str   # lab | cli | resume
    stretch: int

    def line(self) -> bytes:
        return (json.dumps(asdict(self)) + "\n").encode()

    def describe(self) -> str:
        """E.g. 'g82 cpg.tau 0.6 -> 0.88 (lab)'."""
        return f"g{self.generation} {self.key} {_text(self.old)} -> {_text(self.new)} " \
               f"({self.source})"


def _text(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def config_diff(old: LabConfig, new: LabConfig) -> list[tuple[str, Any, Any]]:
    """(key, old value, new value) for every setting that differs, in the config's order."""
    a, b = old.to_dict(), new.to_dict()
    return [(f"{s}.{k}", a[s][k], b[s][k]) for s in a for k in a[s] if a[s][k] != b[s][k]]


def parse_changes(data: bytes) -> list[Change]:
    """The changes in a changes.jsonl's bytes; a torn or unreadable line ends the list."""
    out: list[Change] = []
    for raw in data.splitlines(keepends=True):
        if not raw.endswith(b"\n"):
            break
        try:
            item = json.loads(raw)
            out.append(Change(int(item["generation"]), str(item["key"]), item["old"],
                              item["new"], str(item["source"]), int(item["stretch"])))
        except (ValueError, KeyError, TypeError):
            break
    return out


def read_changes(run: str | Path) -> list[Change]:
    """The settings changes of a run directory, oldest first (none: an empty list)."""
    path = Path(run) / CHANGES_FILE
    with contextlib.suppress(FileNotFoundError):
        return parse_changes(path.read_bytes())
    return []


def stretch_file(stretch: int) -> str:
    """Where a run directory keeps the best genome of a stretch (relative to it)."""
    return f"{BESTS_DIR}/stretch-{stretch}.yaml"


def stretch_ranges(changes: list[Change], generations: int) -> dict[int, tuple[int, int]]:
    """Each stretch's first and last generation, of a run at ``generations``; a stretch that
    starts after the last generation (a change waiting for the next one) is left out."""
    starts = {1: 1}
    for c in changes:
        starts.setdefault(c.stretch, c.generation)
    ordered = sorted(starts.items())
    out = {}
    for i, (stretch, first) in enumerate(ordered):
        last = ordered[i + 1][1] - 1 if i + 1 < len(ordered) else generations
        if first <= last:
            out[stretch] = (first, last)
    return out


def describe_changes(changes: list[Change]) -> str:
    """Changes in a few words, e.g. 'tau 0.6 -> 0.88, elites 30 -> 20'."""
    return ", ".join(f"{c.key.split('.')[-1].replace('_', ' ')} {_text(c.old)} -> "
                     f"{_text(c.new)}" for c in changes)


def describe_stretch(stretch: int, changes: list[Change]) -> str:
    """What started a stretch ('first settings' for stretch 1)."""
    if stretch == 1:
        return "first settings"
    started = [c for c in changes if c.stretch == stretch and c.key not in LENGTH_KEYS]
    return describe_changes(started) or "settings changed"
