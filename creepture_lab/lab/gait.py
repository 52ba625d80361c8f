"""The gait as CPG researchers draw it, from one recording: a footfall diagram (bars where
each circle touches the ground), joint angles over time, and the CPG network as a graph."""

from __future__ import annotations

import html
import math

import numpy as np

from .. import CPGConfig, Genome

POINTS = 400  # samples per chart line: enough to read, cheap to send


def sample(n: int) -> np.ndarray:
    """Indices of about POINTS evenly spaced samples of n."""
    return np.arange(0, n, max(1, n // POINTS))


def footfall(contacts: np.ndarray, dt: float) -> tuple[np.ndarray, list[np.ndarray]]:
    """x (s) and one series per circle: its lane number (1 = the tail's left circle) where it
    touches the ground, NaN (a gap) where it does not: drawn thick, that is the diagram."""
    idx = sample(len(contacts))
    x = idx * dt
    lanes = [np.where(contacts[idx, j], float(j + 1), np.nan) for j in range(contacts.shape[1])]
    return x, lanes


def contact_fractions(contacts: np.ndarray) -> np.ndarray:
    """The fraction of ticks each circle spends on the ground."""
    return contacts.mean(axis=0)


def angles(joint_angles: np.ndarray, dt: float) -> tuple[np.ndarray, list[np.ndarray]]:
    idx = sample(len(joint_angles))
    return idx * dt, [np.degrees(joint_angles[idx, j]) for j in range(joint_angles.shape[1])]


def reflex_signs(genome: Genome, cpg: CPGConfig) -> np.ndarray | None:
    """Each CPG's feedback sign (+1, -1, 0) when its gain is evolved (k w_ii), else None."""
    if cpg.feedback == "none" or cpg.feedback_gains == "shared":
        return None
    return np.sign(np.diag(genome.weights) * cpg.feedback_gain).astype(int)


def network_svg(genome: Genome, width: int = 340, reflexes: np.ndarray | None = None) -> str:
    """The CPG network: joints as nodes along the body (tail left, left/right joints of each
    segment below/above), numbered from 1 as body.damage counts them; an arrow from j to i
    for each weight w_ij = +1 (excitatory, green) or -1 (inhibitory, red). ``reflexes``
    (from :func:`reflex_signs`) rings each CPG whose feedback gain k w_ii is positive
    (green) or negative (red)."""
    num = genome.num
    segments = num // 2
    height = 150
    pad = 24
    step = (width - 2 * pad) / max(segments - 1, 1) if segments > 1 else 0
    pos = {}
    for i in range(num):
        k, right = divmod(i, 2)
        shift = 10 if right else -10
        x = pad + k * step + shift if segments > 1 else width / 2 + 3 * shift
        pos[i] = (x, 45 if right else 105)
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="10">',
             '<defs>' + "".join(
                 f'<marker id="a{c}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="5" '
                 f'markerHeight="5" orient="auto"><path d="M0,0L10,5L0,10z" fill="{col}"/>'
                 f'</marker>' for c, col in (("p", "#2f9e44"), ("n", "#e03131"))) + '</defs>']
    w = genome.weights
    for i in range(num):
        for j in range(num):
            if i == j or w[i, j] == 0:
                continue
            (x1, y1), (x2, y2) = pos[j], pos[i]
            bend = 18 if j < i else -18
            mx, my = (x1 + x2) / 2, (y1 + y2) / 2 + bend
            d = math.hypot(x2 - mx, y2 - my) or 1.0
            ex, ey = x2 - (x2 - mx) / d * 9, y2 - (y2 - my) / d * 9  # stop at the node
            kind, colour = ("p", "#2f9e44") if w[i, j] > 0 else ("n", "#e03131")
            parts.append(f'<path d="M{x1:.1f},{y1:.1f} Q{mx:.1f},{my:.1f} {ex:.1f},{ey:.1f}" '
                         f'fill="none" stroke="{colour}" stroke-width="1.2" opacity="0.75" '
                         f'marker-end="url(#a{kind})"/>')
    for i, (x, y) in pos.items():
        if reflexes is not None and reflexes[i]:
            ring = "#2f9e44" if reflexes[i] > 0 else "#e03131"
            parts.append(f'<circle class="reflex" cx="{x:.1f}" cy="{y:.1f}" r="11" '
                         f'fill="none" stroke="{ring}" stroke-width="2"/>')
        parts.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="8" fill="#3b3b46"/>'
                     f'<text x="{x:.1f}" y="{y + 3.5:.1f}" fill="white" '
                     f'text-anchor="middle">{i + 1}</text>')
    parts.append(f'<text x="4" y="{height - 4}" fill="#666">tail</text>'
                 f'<text x="{width - 4}" y="{height - 4}" fill="#666" text-anchor="end">'
                 'head</text>'
                 f'<text x="4" y="12" fill="#2f9e44">{html.escape("→ +1")}</text>'
                 f'<text x="40" y="12" fill="#e03131">{html.escape("→ -1")}</text>'
                 '<text x="76" y="12" fill="#666">joints 2k-1: left, 2k: right</text>')
    if reflexes is not None:
        on = int(np.count_nonzero(reflexes))
        parts.append(f'<text x="{width - 4}" y="12" fill="#666" text-anchor="end">'
                     f'ringed: reflex ({on} of {num})</text>')
    parts.append("</svg>")
    return "".join(parts)
