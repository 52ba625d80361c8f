"""Fitness (paper eq. 6): fitness = distance - gamma * energy / num."""

from __future__ import annotations

INVALID_FITNESS = float("-inf")
"""The fitness of a creature whose physics blew up: below every real score."""


def fitness_value(distance: float, energy: float, gamma: float, num: int) -> float:
    """Eq. 6. ``num`` is the number of joints (2 * segments), as in the original."""
    return distance - gamma * energy / num


def worst_window_fitness(distances: list[float], energies: list[float], gamma: float,
                         num: int) -> float:
    """Beyond the paper: the window cut in W equal parts, fitness = W x the worst part's
    eq. 6. ``distances`` and ``energies`` are cumulative at the end of each part. A gait that
    keeps going scores its full distance; one that stalls in any part scores low."""
    parts, d0, e0 = [], 0.0, 0.0
    for d, e in zip(distances, energies):
        parts.append(fitness_value(d - d0, e - e0, gamma, num))
        d0, e0 = d, e
    return len(parts) * min(parts)
