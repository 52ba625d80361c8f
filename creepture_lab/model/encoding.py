"""How a search's genes become a genome (``genome.encoding``).

``direct`` (the paper): the genes are the genome, (2 x segments)^2 weights and 8 x segments
initial states; they grow with the body.

``wave``: the genes are a 2-segment genome, copied along the body as lamprey and salamander
CPG chains copy one segment's network (Ijspeert et al.), so that they do not grow with it.
With CPGs 2k and 2k + 1 driving segment k's joints (model.md) and W the 4 x 4 weights of
the 2-segment genome, in 2 x 2 blocks:

- segment 0, the tail (whose left joint starts with the shorter gap, model.md), couples
  its own CPGs by W[0:2, 0:2]; every other segment by W[2:4, 2:4];
- segment k takes input from segment k + 1 by W[0:2, 2:4], and from segment k - 1 by
  W[2:4, 0:2]; other segments are not coupled;
- initial states: segment 0 takes the first segment's 2 x 4 states a, the last segment
  the second's b, and segment k in between (1 - t) a + t b with t = k / (segments - 1).

So at 2 segments ``wave`` is the identity, a wave genome's file holds its genes (``genes``
reads them back) and any 2-segment genome, the paper's champions too, grows to any length.
The choice and its pilot: docs/notebook.md, issue 34.
"""

from __future__ import annotations

import numpy as np

from ..errors import GenomeError
from .genome import Genome

WAVE_SEGMENTS = 2  # a wave genome's genes are a genome of this many segments


def gene_segments(encoding: str, segments: int) -> int:
    """Segments of the genome a search evolves for a body of ``segments``."""
    return WAVE_SEGMENTS if encoding == "wave" else segments


def expand(encoding: str, weights: np.ndarray, states: np.ndarray, segments: int
           ) -> tuple[np.ndarray, np.ndarray]:
    """Genes, stacked ((n, g, g) weights, (n, g, 4) states), as genomes of ``segments``."""
    if encoding == "direct":
        return weights, states
    n, num = weights.shape[0], 2 * segments
    full = np.zeros((n, num, num), dtype=weights.dtype)
    for k in range(segments):
        own = slice(0, 2) if k == 0 else slice(2, 4)
        rows = slice(2 * k, 2 * k + 2)
        full[:, rows, rows] = weights[:, own, own]
        if k + 1 < segments:
            full[:, rows, 2 * k + 2:2 * k + 4] = weights[:, 0:2, 2:4]
        if k > 0:
            full[:, rows, 2 * k - 2:2 * k] = weights[:, 2:4, 0:2]
    first, last = states[:, 0:2], states[:, 2:4]
    t = np.arange(segments, dtype=np.float64) / max(1, segments - 1)
    # (1 - t) a + t b: exactly a at t = 0 and b at t = 1 (a + t (b - a) is not)
    t = t[None, :, None, None]
    mixed = (1.0 - t) * first[:, None] + t * last[:, None]
    return full, np.clip(mixed.reshape(n, num, 4), -1.0, 1.0)


def expand_genome(encoding: str, genes: Genome, segments: int) -> Genome:
    weights, states = expand(encoding, genes.weights[None], genes.initial_state[None], segments)
    return Genome(weights[0], states[0])


def genes(genome: Genome) -> Genome:
    """The 2-segment genes of a genome ``wave`` made (or of any 2-segment genome)."""
    w, s = genome.weights, genome.initial_state
    g = Genome(np.block([[w[0:2, 0:2], w[0:2, 2:4]], [w[2:4, 0:2], w[-2:, -2:]]])
               if genome.segments > 1 else np.pad(w, ((0, 2), (0, 2))),
               np.concatenate([s[0:2], s[-2:]]))
    if expand_genome("wave", g, genome.segments) != genome:
        raise GenomeError(f"this {genome.segments}-segment genome is not a wave genome (its "
                          "segments are not copies of one another): only a wave genome or "
                          "a 2-segment genome grows to another length")
    return g


def grow(genome: Genome, segments: int) -> Genome:
    """A wave genome (or a 2-segment genome) on a body of ``segments``."""
    return expand_genome("wave", genes(genome), segments)
