"""How much a gait hinges on the last bits of its start (docs/numerics.md): the genome
replayed with its initial states jittered, and the spread of the distances it walks."""

from __future__ import annotations

import statistics
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

from ..model.config import LabConfig
from ..model.genome import Genome
from ..model.simulation import simulate
from ..runs.lifecycle import check_stop

JITTER = 1e-9    # the default jitter: a thousand times a state's last bit, far below any
REPEATS = 20     # physical meaning, enough to move a chaotic gait


@dataclass(frozen=True)
class Spread:
    """The distances at one time over the jittered replays, and the genome's own."""

    seconds: float
    own: float
    median: float
    low: float
    high: float

    @property
    def width(self) -> float:
        """high - low."""
        return self.high - self.low

    @property
    def relative(self) -> float:
        """width / |median| (inf when the median is 0)."""
        return self.width / abs(self.median) if self.median else float("inf")

    def to_dict(self) -> dict[str, Any]:
        return {**asdict(self), "width": self.width, "relative": self.relative}

    def describe(self) -> str:
        return (f"distance at {self.seconds:g} s: median {self.median:.4g}, "
                f"{self.low:.4g} to {self.high:.4g} (spread {self.width:.3g}, "
                f"{100 * self.relative:.1f} % of the median; its own {self.own:.4g})")


def jitter_spread(genome: Genome, config: LabConfig, eps: float = JITTER,
                  repeats: int = REPEATS, seconds: Sequence[float] = (60.0,)
                  ) -> list[Spread]:
    """Replay ``genome`` and ``repeats`` copies of it with initial states moved by up to
    ``eps`` (``Genome.jittered``, the copies the robust fitness uses) in one batch, plain
    (no robust fitness); the spread of their distances at each of ``seconds``."""
    plain = config.with_value("fitness.jitters", 0)
    times = sorted(set(seconds))
    if repeats < 1:
        raise ValueError("jitter_spread needs at least one jittered copy")
    genomes, results = [genome, *genome.jittered(eps, repeats)], []
    for start in range(0, len(genomes), 25):  # batches of a sensible size
        results += simulate(genomes[start:start + 25], plain, times, check=check_stop)
    out = []
    for t in times:
        jittered = [r.distances[t] for r in results[1:]]
        out.append(Spread(t, results[0].distances[t], statistics.median(jittered),
                          min(jittered), max(jittered)))
    return out
