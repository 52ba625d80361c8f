"""Both engines against the original C++/Box2D program, on 400 random genomes it evaluated
(tests/data/box2d-reference.json, from ../shared/reference). Prints, and writes to
tests/artifacts/reference.json, every correlation and median.

The whole set is marked ``slow`` (CI runs it: ``pytest -m slow``); the default suite checks a
fixed sample of it, the first ``SAMPLE`` genomes of each segment count."""

import json
from pathlib import Path

import numpy as np
import pytest

from creepture_lab.model.config import load_config
from creepture_lab.model.genome import Genome
from creepture_lab.model.simulation import simulate

pytest.importorskip("Box2D", reason="the box2d engine needs the [box2d] extra")

DATA = Path(__file__).parent / "data" / "box2d-reference.json"
ARTIFACTS = Path(__file__).parent / "artifacts"
TIMES = {5.0: "distance_5s", 10.0: "distance_10s", 20.0: "distance"}
BOX2D_PEARSON_20S = {2: 0.93, 3: 0.85, 4: 0.75, 5: 0.70}  # issue 8's goals
SAMPLE = 20
SAMPLE_PYMUNK_R5 = {2: 0.85, 3: 0.78, 4: 0.70, 5: 0.65}  # the sample: 0.90, 0.83, 0.75, 0.70


def _compare(engine: str, count: int | None = None) -> dict[int, dict[str, float]]:
    """Per segment count, correlations and medians of the first ``count`` genomes (all)."""
    out = {}
    for group in json.loads(DATA.read_text())["sets"]:
        segments = group["segments"]
        group = {**group, "genomes": group["genomes"][:count]}
        cfg = load_config("original").with_overrides({"body.segments": segments,
                                                      "body.engine": engine})
        genomes = [Genome(g["weights"], g["initial_state"]) for g in group["genomes"]]
        results = []
        for k in range(0, len(genomes), 25):
            results += simulate(genomes[k:k + 25], cfg, times=tuple(TIMES))
        row = {}
        for t, key in TIMES.items():
            mine = np.array([r.distances[t] for r in results])
            theirs = np.array([g[key] for g in group["genomes"]])
            row[f"r_{t:g}s"] = float(np.corrcoef(mine, theirs)[0, 1])
            row[f"median_{t:g}s"] = float(np.median(mine))
            row[f"original_median_{t:g}s"] = float(np.median(theirs))
        energy = np.array([r.energy for r in results])
        row["energy_max_rel_error"] = float(np.max(np.abs(
            energy / np.array([g["energy"] for g in group["genomes"]]) - 1)))
        out[segments] = row
    return out


@pytest.fixture(scope="module")
def sample():
    return {engine: _compare(engine, SAMPLE) for engine in ("box2d", "pymunk")}


def test_box2d_engine_matches_the_original_tick_for_tick_on_a_sample(sample):
    for segments, row in sample["box2d"].items():
        assert row["r_5s"] > 0.99, (segments, row)
        assert abs(row["median_5s"] - row["original_median_5s"]) < 1.0, (segments, row)
        assert row["energy_max_rel_error"] < 1e-9, (segments, row)


def test_pymunk_engine_tracks_the_original_on_a_sample(sample):
    # floors below what this fixed sample gives (the whole set's are in the slow tests)
    for segments, row in sample["pymunk"].items():
        assert row["r_5s"] > SAMPLE_PYMUNK_R5[segments], (segments, row)
        assert row["energy_max_rel_error"] < 1e-9, (segments, row)


@pytest.fixture(scope="module")
def report():
    rows = {engine: _compare(engine) for engine in ("box2d", "pymunk")}
    ARTIFACTS.mkdir(exist_ok=True)
    (ARTIFACTS / "reference.json").write_text(json.dumps(rows, indent=2))
    for engine, by_segments in rows.items():
        for s, row in by_segments.items():
            print(f"{engine} {s} segments: " + ", ".join(
                f"r {t:g} s {row[f'r_{t:g}s']:.3f} (median {row[f'median_{t:g}s']:.2f} vs "
                f"{row[f'original_median_{t:g}s']:.2f})" for t in TIMES))
    return rows


@pytest.mark.slow
def test_box2d_engine_with_the_original_preset_tracks_the_original(report):
    for segments, goal in BOX2D_PEARSON_20S.items():
        row = report["box2d"][segments]
        assert row["r_5s"] > 0.99, (segments, row)  # the same engine, before chaos takes over
        assert row["r_20s"] >= goal, (segments, row)
        for t in (5, 10):
            assert abs(row[f"median_{t}s"] - row[f"original_median_{t}s"]) < 1.0, (segments, row)
        assert row["energy_max_rel_error"] < 1e-9  # the same CPG, to the last digits


@pytest.mark.slow
def test_pymunk_engine_tracks_box2d_until_chaos_takes_over(report):
    # Regression floors below what the calibration reached (the note has the numbers);
    # past 5 s the model's chaos dominates either engine.
    for segments in BOX2D_PEARSON_20S:
        row = report["pymunk"][segments]
        assert row["r_5s"] > 0.65 and row["r_20s"] > 0.4, (segments, row)
        assert abs(row["median_5s"] - row["original_median_5s"]) < 1.0, (segments, row)
        assert row["energy_max_rel_error"] < 1e-9
