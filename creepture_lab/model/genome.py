"""The genome (paper 2.3): CPG coupling weights and initial neuron states, and its file format.

A genome file (``format: creepture-genome/1``) holds the genome, the full config it was
evaluated under and the result of that evaluation, so one file alone reproduces it. Floats are
written with full precision (repr): the model is chaotic, so rounding a state moves a distance.
"""

from __future__ import annotations

import hashlib
import math
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import ConfigError, GenomeError
from .config import MAX_SEGMENTS, LabConfig
from .yamlio import dump_yaml, load_yaml, read_text

GENOME_FORMAT = "creepture-genome/2"
LEGACY_FORMAT = "creepture-genome/1"  # creepture-lab 0.1: its config is for the old body
RESULT_KEYS = ("fitness", "distance", "energy", "generation", "seed", "stretch")


@dataclass(eq=False)
class Genome:
    """``weights`` w_ij (num x num, in {-1, 0, 1}; the diagonal is not a coupling, and only
    scales feedback with ``cpg.feedback_gains: evolved``) and ``initial_state``
    (num x 4: u1(0), v1(0), u2(0), v2(0) of each CPG, in [-1, 1]); num = 2 * segments."""

    weights: np.ndarray
    initial_state: np.ndarray

    def __post_init__(self) -> None:
        self.weights = np.asarray(self.weights)
        self.initial_state = np.asarray(self.initial_state)
        validate_arrays(self.weights, self.initial_state)
        self.weights = self.weights.astype(np.int8)
        self.initial_state = self.initial_state.astype(np.float64)

    @property
    def num(self) -> int:
        return int(self.weights.shape[0])

    @property
    def segments(self) -> int:
        return self.num // 2

    @classmethod
    def random(cls, segments: int, rng: np.random.Generator) -> Genome:
        """Weights uniform over {-1, 0, 1}, states uniform in [-1, 1] (model.md)."""
        num = 2 * segments
        return cls(rng.integers(-1, 2, size=(num, num), dtype=np.int8),
                   rng.uniform(-1.0, 1.0, size=(num, 4)))

    def jittered(self, eps: float, count: int, seed: int = 0) -> list[Genome]:
        """``count`` copies with each initial state moved by eps * U(-1, 1) (kept in
        [-1, 1]), drawn from a seed made of the genome's own bits and ``seed`` (0: its bits
        alone): the same copies in any batch, process or machine."""
        salt = seed.to_bytes(8, "little") if seed else b""
        digest = hashlib.sha256(self.weights.tobytes() + self.initial_state.tobytes()
                                + salt).digest()
        rng = np.random.default_rng(int.from_bytes(digest[:8], "little"))
        return [Genome(self.weights, np.clip(self.initial_state + eps * rng.uniform(
            -1.0, 1.0, self.initial_state.shape), -1.0, 1.0)) for _ in range(count)]

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Genome) and np.array_equal(self.weights, other.weights)
                and np.array_equal(self.initial_state, other.initial_state))

    def to_yaml(self, config: LabConfig, result: dict[str, Any] | None = None) -> str:
        return SavedGenome(self, config, result or {}).to_yaml()

    @classmethod
    def from_yaml(cls, text: str | bytes) -> Genome:
        return SavedGenome.from_yaml(text).genome


def validate_arrays(weights: np.ndarray, initial_state: np.ndarray) -> None:
    """Shapes and values of a genome's arrays; raises GenomeError naming what is wrong."""
    if weights.ndim != 2 or weights.shape[0] != weights.shape[1] or weights.shape[0] % 2:
        raise GenomeError(f"weights must be a num x num array with num = 2 * segments; "
                          f"got shape {weights.shape}")
    num = weights.shape[0]
    if not 2 <= num <= 2 * MAX_SEGMENTS:
        raise GenomeError(f"a genome must have 1 to {MAX_SEGMENTS} segments; got {num // 2}")
    if initial_state.shape != (num, 4):
        raise GenomeError(f"initial_state must be {num} x 4 for {num // 2} segments; "
                          f"got shape {initial_state.shape}")
    if weights.dtype.kind not in "iu" or not np.isin(weights, (-1, 0, 1)).all():
        raise GenomeError("weights must be integers in {-1, 0, 1}")
    if initial_state.dtype.kind not in "iuf" or not np.isfinite(initial_state).all():
        raise GenomeError("initial_state must be finite numbers")
    if (np.abs(initial_state) > 1.0).any():
        raise GenomeError("initial_state values must be in [-1, 1]")


def _matrix(value: Any, rows: int, cols: int, key: str, kind: str) -> np.ndarray:
    """A YAML nested list -> array, checking sizes and element types before converting."""
    if not isinstance(value, list) or len(value) != rows:
        raise GenomeError(f"{key} must be a list of {rows} rows")
    out = np.empty((rows, cols), dtype=np.float64 if kind == "float" else np.int64)
    for r, row in enumerate(value):
        if not isinstance(row, list) or len(row) != cols:
            raise GenomeError(f"{key} row {r} must be a list of {cols} numbers")
        for c, x in enumerate(row):
            ok = (isinstance(x, int) if kind == "int" else isinstance(x, (int, float)))
            if isinstance(x, bool) or not ok:
                want = "an integer" if kind == "int" else "a number"
                raise GenomeError(f"{key}[{r}][{c}] must be {want}; got {x!r}")
            if kind == "float" and not math.isfinite(x):
                raise GenomeError(f"{key}[{r}][{c}] must be finite; got {x!r}")
            if kind == "int" and x not in (-1, 0, 1):
                raise GenomeError(f"{key}[{r}][{c}] must be -1, 0 or 1; got {x!r}")
            out[r, c] = x
    return out


@dataclass
class SavedGenome:
    """A genome file: the genome, the config it was evaluated under, and that result."""

    genome: Genome
    config: LabConfig
    result: dict[str, Any] = field(default_factory=dict)
    legacy: bool = False  # a creepture-lab 0.1 file: config is the paper preset, not its own
    machine: dict[str, str] = field(default_factory=dict)  # where result was computed

    def to_yaml(self) -> str:
        if self.config.body.segments != self.genome.segments:
            raise GenomeError(f"genome has {self.genome.segments} segments but the config "
                              f"says {self.config.body.segments}")
        result = {k: self.result[k] for k in RESULT_KEYS if k in self.result}
        for k, v in result.items():
            result[k] = int(v) if k in ("generation", "seed", "stretch") else float(v)
        return dump_yaml({
            "format": GENOME_FORMAT,
            "segments": self.genome.segments,
            "weights": self.genome.weights.tolist(),
            "initial_state": self.genome.initial_state.tolist(),
            "config": self.config.to_dict(),
            "result": result,
            **({"machine": dict(self.machine)} if self.machine else {}),
        })

    @classmethod
    def from_yaml(cls, text: str | bytes) -> SavedGenome:
        data = load_yaml(text, "genome file", GenomeError)
        if not isinstance(data, dict):
            raise GenomeError("a genome file must be a mapping (format, segments, weights, ...)")
        unknown = set(data) - {"format", "segments", "weights", "initial_state", "config",
                               "result", "machine"}
        if unknown:
            raise GenomeError(f"unknown key in genome file: {sorted(map(str, unknown))[0]}")
        legacy = data.get("format") == LEGACY_FORMAT
        if data.get("format") != GENOME_FORMAT and not legacy:
            raise GenomeError(f"not a genome file: format must be {GENOME_FORMAT!r}; "
                              f"got {data.get('format')!r}")
        segments = data.get("segments")
        if isinstance(segments, bool) or not isinstance(segments, int) or \
                not 1 <= segments <= MAX_SEGMENTS:
            raise GenomeError(f"segments must be an integer in [1, {MAX_SEGMENTS}]; "
                              f"got {segments!r}")
        num = 2 * segments
        weights = _matrix(data.get("weights"), num, num, "weights", "int")
        states = _matrix(data.get("initial_state"), num, 4, "initial_state", "float")
        try:
            # A 0.1 file's config describes the earlier body model, which no longer exists.
            config = LabConfig.from_dict({"body": {"segments": segments}} if legacy
                                         else data.get("config") or
                                         {"body": {"segments": segments}})
        except ConfigError as exc:
            raise GenomeError(f"genome file's config: {exc}") from None
        if config.body.segments != segments:
            raise GenomeError(f"genome has {segments} segments but its config says "
                              f"{config.body.segments}")
        result = data.get("result") or {}
        if not isinstance(result, dict):
            raise GenomeError("result must be a mapping")
        for k, v in result.items():
            if k not in RESULT_KEYS:
                raise GenomeError(f"unknown key result.{k} (known: {', '.join(RESULT_KEYS)})")
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise GenomeError(f"result.{k} must be a number; got {v!r}")
        return cls(Genome(weights, states), config, {} if legacy else result, legacy,
                   _machine(data.get("machine")))


def _machine(data: Any) -> dict[str, str]:
    """A genome file's ``machine``: names to short strings (numerics.machine())."""
    if data is None:
        return {}
    if not isinstance(data, dict) or len(data) > 32 or not all(
            isinstance(k, str) and isinstance(v, (str, int, float)) and len(str(v)) <= 200
            for k, v in data.items()):
        raise GenomeError("machine must be a mapping of names to short values")
    return {k: str(v) for k, v in data.items()}


def load_genome(path: str | os.PathLike[str]) -> SavedGenome:
    """A genome file (``creepture-genome/2``, or a 0.1 file): genome, config, result."""
    return SavedGenome.from_yaml(read_text(path, "genome file", GenomeError))
