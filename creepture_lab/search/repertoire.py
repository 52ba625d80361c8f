"""A map-elites run's archive on disk (``archive.npz``) and ``Repertoire``, its reader.

One row per filled cell, in cell-index order: the cell (I along ``search.descriptor_x``, J
along ``descriptor_y``; index = I * cells_y + J), the elite's fitness, every behaviour
descriptor (``descriptors.NAMES``), its distance and energy, the generation that found it,
and its genome (weights as int8, initial states as float64, both exact). The file also holds
the run's config, so it alone replays any cell. Reading it needs numpy only, not pyribs.
"""

from __future__ import annotations

import io
import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import __version__
from ..errors import RunError
from ..model.config import LabConfig
from ..model.descriptors import NAMES
from ..model.genome import Genome, SavedGenome
from ..model.yamlio import read_text

ARCHIVE_FORMAT = "creepture-archive/1"
ARCHIVE_FILE = "archive.npz"
MAX_ARCHIVE_BYTES = 1 << 31  # a 100 x 100 grid of 64-segment genomes is 1.4 GB


@dataclass(frozen=True)
class Elites:
    """The filled cells of an archive, one row each, in cell-index order."""

    index: np.ndarray        # int64: the flat cell index
    fitness: np.ndarray
    descriptors: np.ndarray  # (cells, len(NAMES)), normalised to [0, 1]
    distance: np.ndarray
    energy: np.ndarray
    found: np.ndarray        # int32: the generation that put the elite there
    weights: np.ndarray      # int8 (cells, num, num)
    states: np.ndarray       # (cells, num, 4)

    def __len__(self) -> int:
        return len(self.index)

    def arrays(self, prefix: str = "") -> dict[str, np.ndarray]:
        return {prefix + name: getattr(self, name) for name in self.__dataclass_fields__}

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray], prefix: str = "") -> Elites:
        return cls(**{name: arrays[prefix + name] for name in cls.__dataclass_fields__})


def qd_score(fitness: np.ndarray, offset: float) -> float:
    """Sum over the filled cells (in index order) of fitness - offset."""
    return float(np.sum(np.asarray(fitness, dtype=np.float64) - offset))


def archive_bytes(elites: Elites, config: LabConfig, generation: int) -> bytes:
    """The ``archive.npz`` of these elites, found by generation ``generation``."""
    search = config.search
    meta = {"format": ARCHIVE_FORMAT, "version": __version__, "generation": generation,
            "axes": [search.descriptor_x, search.descriptor_y],
            "dims": [search.cells_x, search.cells_y], "descriptors": list(NAMES),
            "config": config.to_yaml()}
    cells = np.stack(np.unravel_index(elites.index, (search.cells_x, search.cells_y)), axis=1)
    buf = io.BytesIO()
    np.savez_compressed(buf, meta=np.array(json.dumps(meta)),
                        cell=cells.astype(np.int32).reshape(-1, 2),
                        **elites.arrays())  # type: ignore[arg-type]
    return buf.getvalue()


@dataclass(frozen=True, eq=False)
class Repertoire:
    """A map-elites run's archive (``archive.npz``): the best genome found for every filled
    cell of the grid over two behaviour descriptors, with its fitness and descriptors.

    Its arrays have a row per filled cell, in cell-index order (index = I * cells_y + J):
    ``descriptors`` holds every one of ``names``, normalised to [0, 1]; ``axes`` are the
    grid's two. ``config`` is the run's: a cell's genome replays under it to its stored
    fitness, bit for bit. Load it with ``Repertoire.load(run_directory)``."""

    config: LabConfig
    generation: int              # the generation the archive is from
    axes: tuple[str, str]        # the descriptors along I and J
    dims: tuple[int, int]        # cells along I and J
    names: tuple[str, ...]       # the columns of ``descriptors``
    cells: np.ndarray            # int32 (filled cells, 2): I, J
    fitness: np.ndarray
    descriptors: np.ndarray      # (filled cells, len(names))
    distance: np.ndarray
    energy: np.ndarray
    found: np.ndarray            # the generation that put each elite in its cell
    weights: np.ndarray          # int8 (filled cells, num, num)
    states: np.ndarray           # (filled cells, num, 4)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Repertoire:
        """Read a run directory's ``archive.npz`` (or that file named directly)."""
        p = Path(path)
        file = p / ARCHIVE_FILE if p.is_dir() else p
        if p.is_dir() and not file.exists():
            raise RunError(f"{p} has no {ARCHIVE_FILE}: not a map-elites run (or it has not "
                           "finished a generation yet)")
        data = _read(file)
        try:
            with np.load(io.BytesIO(data), allow_pickle=False) as npz:
                arrays = {k: npz[k] for k in npz.files}
            meta = json.loads(str(arrays["meta"]))
            if meta.get("format") != ARCHIVE_FORMAT:
                raise RunError(f"{file} is not a {ARCHIVE_FORMAT} archive")
            config = LabConfig.from_yaml(meta["config"])
            (x, y), (cx, cy) = meta["axes"], meta["dims"]
            elites = Elites.from_arrays(arrays)
            return cls(config, int(meta["generation"]), (str(x), str(y)), (int(cx), int(cy)),
                       tuple(map(str, meta["descriptors"])), arrays["cell"], elites.fitness,
                       elites.descriptors, elites.distance, elites.energy, elites.found,
                       elites.weights, elites.states)
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise RunError(f"{file} is not a readable archive ({exc})") from None

    def __len__(self) -> int:
        return len(self.fitness)

    @property
    def measures(self) -> np.ndarray:
        """(cells, 2): each elite's values of the two axes' descriptors."""
        return self.descriptors[:, [self.names.index(a) for a in self.axes]]

    @property
    def coverage(self) -> float:
        """Fraction of the grid's cells that hold an elite."""
        return len(self) / (self.dims[0] * self.dims[1])

    @property
    def qd_score(self) -> float:
        """Sum over the filled cells of fitness - ``search.qd_offset``."""
        return qd_score(self.fitness, self.config.search.qd_offset)

    def fitness_map(self) -> np.ndarray:
        """(cells_x, cells_y): each cell's elite's fitness, NaN where the cell is empty."""
        grid = np.full(self.dims, np.nan)
        grid[self.cells[:, 0], self.cells[:, 1]] = self.fitness
        return grid

    def best_cell(self) -> tuple[int, int]:
        """The cell of the fittest elite (the first in index order on a tie)."""
        if not len(self):
            raise RunError("the archive is empty")
        i, j = self.cells[int(np.argmax(self.fitness))]
        return int(i), int(j)

    def row(self, cell: tuple[int, int]) -> int:
        """The row of ``cell`` (I, J); a one-line RunError if it is off the grid or empty."""
        i, j = cell
        if not (0 <= i < self.dims[0] and 0 <= j < self.dims[1]):
            raise RunError(f"cell {i},{j} is off the {self.dims[0]} x {self.dims[1]} grid "
                           f"(I in 0..{self.dims[0] - 1}, J in 0..{self.dims[1] - 1})")
        hit = np.flatnonzero((self.cells[:, 0] == i) & (self.cells[:, 1] == j))
        if not hit.size:
            raise RunError(f"cell {i},{j} is empty ({len(self)} of "
                           f"{self.dims[0] * self.dims[1]} cells are filled)")
        return int(hit[0])

    def genome(self, cell: tuple[int, int]) -> Genome:
        """The genome of the elite in ``cell``."""
        r = self.row(cell)
        return Genome(self.weights[r], self.states[r])

    def saved(self, cell: tuple[int, int]) -> SavedGenome:
        """The elite of ``cell`` as a genome file would hold it: genome, config, result."""
        r = self.row(cell)
        result = {"fitness": float(self.fitness[r]), "distance": float(self.distance[r]),
                  "energy": float(self.energy[r]), "generation": int(self.found[r]),
                  "seed": self.config.ga.seed}
        return SavedGenome(self.genome(cell), self.config, result)

    def cell_descriptors(self, cell: tuple[int, int]) -> dict[str, float]:
        """Every descriptor of the elite in ``cell``, by name."""
        return dict(zip(self.names, self.descriptors[self.row(cell)].tolist()))


def _read(file: Path) -> bytes:
    return read_text(file, "archive", RunError, limit=MAX_ARCHIVE_BYTES)
