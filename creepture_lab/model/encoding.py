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
- initial states (``genome.wave_states``), from the first segment's 2 x 4 states a and the
  second's b: ``alternate`` (the default), segment k takes a for even k and b for odd k, so
  that every segment starts from a state one of the two had; ``linear`` (the rule before
  it, and what files made before the key grow by), segment 0 takes a, the last segment b,
  and segment k in between (1 - t) a + t b with t = k / (segments - 1).

So at 2 segments ``wave`` is the identity (under either state rule), a wave genome's file
holds its genes (``genes`` reads them back) and any 2-segment genome, the paper's champions
too, grows to any length.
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


def expand(encoding: str, weights: np.ndarray, states: np.ndarray, segments: int,
           wave_states: str = "alternate") -> tuple[np.ndarray, np.ndarray]:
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
    return full, _wave_states(states, segments, wave_states).reshape(n, num, 4)


def _wave_states(states: np.ndarray, segments: int, rule: str) -> np.ndarray:
    """(n, segments, 2, 4): each segment's initial states under the rule."""
    first, second = states[:, None, 0:2], states[:, None, 2:4]
    k = np.arange(segments)[None, :, None, None]
    if rule == "alternate":
        out: np.ndarray = np.where(k % 2 == 0, first, second)
    else:
        t = k / max(1, segments - 1)
        # (1 - t) a + t b: exactly a at t = 0 and b at t = 1 (a + t (b - a) is not)
        out = np.clip((1.0 - t) * first + t * second, -1.0, 1.0)
    return out


def expand_genome(encoding: str, genes: Genome, segments: int,
                  wave_states: str = "alternate") -> Genome:
    weights, states = expand(encoding, genes.weights[None], genes.initial_state[None],
                             segments, wave_states)
    return Genome(weights[0], states[0])


def genes(genome: Genome, wave_states: str = "alternate") -> Genome:
    """The 2-segment genes of a genome ``wave`` made under the state rule (or of any
    2-segment genome)."""
    w, s = genome.weights, genome.initial_state
    second = s[2:4] if wave_states == "alternate" and genome.segments > 1 else s[-2:]
    g = Genome(np.block([[w[0:2, 0:2], w[0:2, 2:4]], [w[2:4, 0:2], w[-2:, -2:]]])
               if genome.segments > 1 else np.pad(w, ((0, 2), (0, 2))),
               np.concatenate([s[0:2], second]))
    if expand_genome("wave", g, genome.segments, wave_states) != genome:
        raise GenomeError(f"this {genome.segments}-segment genome is not a wave genome with "
                          f"{wave_states} states (its segments are not copies of one "
                          "another): only a wave genome or a 2-segment genome grows to "
                          "another length")
    return g


def grow(genome: Genome, segments: int, wave_states: str = "alternate") -> Genome:
    """A wave genome (or a 2-segment genome) on a body of ``segments``, its initial states
    under the rule it was made with (``genome.wave_states``)."""
    return expand_genome("wave", genes(genome, wave_states), segments, wave_states)
