"""Curves by evaluations: ``compare`` (workflows/compare.py) and the Runs tab's overlay
against evaluations (lab/runs_panel.py)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
from conftest import main_cli

from creepture_lab import read_groups, table_of_groups
from creepture_lab.lab.runs_panel import overlay_x, overlay_y

HEADER = ("generation,best_fitness,mean_fitness,worst_fitness,best_distance,evaluations,"
          "wall_seconds,weight_diversity,state_spread,window_seconds,stretch\n")


def fake_run(path, rows):
    """A run directory whose history.csv has these (evaluations, best_fitness) rows."""
    path.mkdir(parents=True)
    lines = [f"{g},{b},0,0,{b + 1},{e},1,0,0,20,1\n" for g, (e, b) in enumerate(rows, 1)]
    (path / "history.csv").write_text(HEADER + "".join(lines))
    return path


def test_each_group_is_the_median_and_quartiles_of_the_best_so_far(tmp_path):
    # generations of 10 (a CMA-ES) and of 30 (a GA), a generation's best falling at times
    fake_run(tmp_path / "cma" / "seed-1", [(10, 1.0), (20, 3.0), (30, 2.0), (40, 5.0)])
    fake_run(tmp_path / "cma" / "seed-2", [(10, 2.0), (20, 2.0), (30, 4.0), (40, 4.0)])
    fake_run(tmp_path / "cma" / "seed-3", [(10, 0.0), (20, 1.0), (30, 1.0), (40, 6.0)])
    fake_run(tmp_path / "ga" / "seed-1", [(30, 2.5), (60, 7.0)])
    cma, ga = read_groups([str(tmp_path / "cma"), f"GA={tmp_path / 'ga'}"])
    assert (cma.name, len(cma.curves), ga.name, len(ga.curves)) == ("cma", 3, "GA", 1)
    # best so far within 30 evaluations: 3, 4 and 1 -> median 3, quartiles 2 and 3.5
    assert cma.quantiles(np.array([30]))[:, 0].tolist() == [2.0, 3.0, 3.5]
    assert math.isnan(cma.quantiles(np.array([5]))[1, 0])    # before any generation ended
    assert math.isnan(cma.quantiles(np.array([50]))[1, 0])   # beyond where the runs got
    text = table_of_groups([cma, ga], [30, 60])
    assert "| cma | 3 | 3.0 [2.0, 3.5] | – |" in text
    assert "| GA | 1 | 2.5 [2.5, 2.5] | 7.0 [7.0, 7.0] |" in text


def test_the_command_prints_the_table_and_draws_the_figure(tmp_path):
    fake_run(tmp_path / "a" / "seed-1", [(10, 1.0), (20, 3.0)])
    out = tmp_path / "curves.png"
    proc = main_cli("compare", tmp_path / "a", "--at", "20", "--out", out)
    assert proc.returncode == 0, proc.stderr
    assert "| a | 1 | 3.0 [3.0, 3.0] |" in proc.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    proc = main_cli("compare", tmp_path / "nothing")
    assert proc.returncode == 2 and "is not a run directory" in proc.stderr


def test_the_overlay_against_evaluations_shares_one_x_and_steps_each_run():
    row = lambda g, e, b: SimpleNamespace(generation=g, evaluations=e, best_fitness=b)  # noqa: E731
    small = [row(1, 10, 1.0), row(2, 20, 2.0), row(3, 30, 3.0)]
    large = [row(1, 25, 5.0), row(2, 50, 6.0)]
    x = overlay_x([small, large], "evaluations")
    assert x.tolist() == [10, 20, 25, 30, 50]
    assert np.allclose(overlay_y(small, "best_fitness", x, "evaluations"),
                       [1, 2, 2, 3, np.nan], equal_nan=True)
    assert np.allclose(overlay_y(large, "best_fitness", x, "evaluations"),
                       [np.nan, np.nan, 5, 5, 6], equal_nan=True)
    by_generation = overlay_x([small, large], "generation")
    assert by_generation.tolist() == [1, 2, 3]
    assert np.allclose(overlay_y(large, "best_fitness", by_generation, "generation"),
                       [5, 6, np.nan], equal_nan=True)
