"""Fitness (paper eq. 6): fitness = distance - gamma * energy / num."""

from __future__ import annotations

INVALID_FITNESS = float("-inf")
"""The fitness of a creature whose physics blew up: below every real score."""


def fitness_value(distance: float, energy: float, gamma: float, num: int) -> float:
    """Eq. 6. ``num`` is the number of joints (2 * segments), as in the original."""
    return distance - gamma * energy / num
