"""The headless commands, end to end, as a user runs them."""

import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from conftest import assert_clean_error, main_cli, run_cli

from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome, SavedGenome
from creepture_lab.model.simulation import simulate
from creepture_lab.runs.run import HISTORY_COLUMNS


def history(path):
    with open(path / "history.csv") as f:
        rows = list(csv.DictReader(f))
    return rows


def without_wall(rows):
    return [{k: v for k, v in r.items() if k != "wall_seconds"} for r in rows]


@pytest.fixture(scope="module")
def evolved(tmp_path_factory):
    """2 segments, population 40, 30 generations: the issue's 'it evolves' run."""
    out = tmp_path_factory.mktemp("run") / "a"
    proc = run_cli("evolve", "--segments", 2, "--population", 40, "--generations", 30,
                   "--seed", 3, "--workers", 2, "--out", out)
    assert proc.returncode == 0, proc.stderr
    return out, proc


def test_evolve_writes_the_run_directory(evolved):
    out, proc = evolved
    rows = history(out)
    assert list(rows[0]) == list(HISTORY_COLUMNS)
    assert [int(r["generation"]) for r in rows] == list(range(1, 31))
    assert int(rows[0]["evaluations"]) == 40 and int(rows[-1]["evaluations"]) == 40 + 29 * 10
    best = [float(r["best_fitness"]) for r in rows]
    assert best == sorted(best)  # elitism: never worse
    assert LabConfig.from_yaml((out / "config.yaml").read_text()).ga.population == 40
    assert "gen 30/30" in proc.stderr and "evals/s" in proc.stderr
    assert not list(out.glob(".*.tmp"))  # atomic writes leave no temp files


def test_it_evolves_far_beyond_random_genomes(evolved):
    out, _ = evolved
    saved = SavedGenome.from_yaml((out / "best.yaml").read_text())
    rng = np.random.default_rng(0)
    cfg = saved.config
    random = simulate([Genome.random(2, rng) for _ in range(60)], cfg)
    distances = [r.distance for r in random]
    assert saved.result["distance"] > 15
    assert saved.result["distance"] > 1.5 * np.percentile(distances, 95)
    assert saved.result["distance"] > np.median(distances) + 15


def test_replay_reproduces_the_stored_fitness_bit_for_bit(evolved):
    out, _ = evolved
    proc = run_cli("replay", out / "best.yaml", "--json")
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    saved = SavedGenome.from_yaml((out / "best.yaml").read_text())
    assert data["fitness"] == saved.result["fitness"]
    assert set(data["distance"]) == {"20", "40", "60"}
    assert data["distance"]["20"] == saved.result["distance"]
    text = run_cli("replay", out / "best.yaml", "--seconds", "10", "30")
    assert "distance at 10 s:" in text.stdout and "(identical)" in text.stdout


def test_same_seed_same_history_whatever_the_worker_count(evolved, tmp_path):
    out, _ = evolved
    again = tmp_path / "b"
    proc = run_cli("evolve", "--segments", 2, "--population", 40, "--generations", 30,
                   "--seed", 3, "--workers", 1, "--out", again)
    assert proc.returncode == 0, proc.stderr
    assert without_wall(history(again)) == without_wall(history(out))
    assert (again / "best.yaml").read_text() == (out / "best.yaml").read_text()


def test_box2d_runs_are_the_same_on_1_and_2_workers_and_replay_bit_for_bit(tmp_path):
    args = ("evolve", "--config", "original", "--engine", "box2d", "--segments", 2,
            "--population", 24, "--elites", 6, "--generations", 4, "--seed", 5)
    one, two = tmp_path / "one", tmp_path / "two"
    for out, workers in ((one, 1), (two, 2)):
        proc = run_cli(*args, "--workers", workers, "--out", out)
        assert proc.returncode == 0, proc.stderr
    assert without_wall(history(one)) == without_wall(history(two))
    assert (one / "best.yaml").read_text() == (two / "best.yaml").read_text()
    saved = SavedGenome.from_yaml((one / "best.yaml").read_text())
    assert saved.config.body.engine == "box2d" and saved.config.cpg.m1 == 720.0
    proc = run_cli("replay", one / "best.yaml", "--json")
    assert json.loads(proc.stdout)["fitness"] == saved.result["fitness"]
    # the same genome under another engine or preset: a different creature
    other = json.loads(run_cli("replay", one / "best.yaml", "--engine", "pymunk",
                               "--json").stdout)
    assert other["fitness"] != saved.result["fitness"]
    paper = run_cli("replay", one / "best.yaml", "--config", "paper")
    assert paper.returncode == 0 and "(under the genome's own config)" in paper.stdout


def test_box2d_not_installed_is_one_line_saying_how_to_install(tmp_path):
    fake = tmp_path / "site" / "Box2D"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text("raise ImportError('no Box2D here')\n")
    env = {**os.environ, "PYTHONPATH": str(tmp_path / "site")}
    for args in (("evolve", "--engine", "box2d", "--out", tmp_path / "x"),
                 ("bench", "--engine", "box2d"),
                 ("serve", "--config", "original", "--engine", "box2d", "--port", "0")):
        proc = subprocess.run([sys.executable, "-m", "creepture_lab", *map(str, args)],
                              capture_output=True, text=True, env=env, timeout=60)
        assert_clean_error(proc, "pip install 'creepture-lab[box2d]'")
    assert not (tmp_path / "x").exists()


def test_bench_reports_json(tmp_path):
    proc = run_cli("bench", "--segments", 1, "--population", 8, "--workers", 2, "--repeats", 1,
                   "--seconds", 2, "--json")
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    for key in ("evals_per_s_1", "evals_per_s_n", "workers", "floor_evals_per_s",
                "overhead_ratio", "speedup", "floor_ms", "worker_busy"):
        assert key in data
    # what the report says, not how fast it was: the figures are consistent with each other
    assert data["workers"] == 2 and math.isfinite(data["evals_per_s_1"])
    assert data["overhead_ratio"] == pytest.approx(data["floor_evals_per_s"] / data["evals_per_s_1"])
    assert set(data["breakdown_ms"]) == {"build", "settle", "cpg", "motors", "physics", "reads",
                                         "checks", "transfer"}


def test_help_and_version():
    assert run_cli("--version").stdout.startswith("creepture-lab ")
    for cmd in ("evolve", "replay", "bench", "serve"):
        proc = run_cli(cmd, "--help")
        assert proc.returncode == 0 and "usage:" in proc.stdout


BAD_CONFIGS = {
    "unknown key": ("cpg:\n  taux: 1\n", "unknown key cpg.taux"),
    "wrong type": ("ga:\n  population: many\n", "ga.population must be a number"),
    "nan": ("cpg:\n  beta: .nan\n", "finite"),
    "out of range": ("ga:\n  mutation_rate: 2\n", "ga.mutation_rate must be in [0, 1]"),
    "not yaml": ("cpg: [unclosed\n", "not valid YAML"),
    "alias bomb": ("a: &a [x, x]\nb: &b [*a, *a]\nc: [*b, *b]\n", "aliases"),
    "deep": ("a: " + "[" * 100 + "]" * 100 + "\n", "nested"),
}


@pytest.mark.parametrize("name", sorted(BAD_CONFIGS))
def test_bad_config_file_is_one_line_exit_2(tmp_path, name):
    text, fragment = BAD_CONFIGS[name]
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    proc = main_cli("evolve", "--config", path, "--out", tmp_path / "run")
    assert_clean_error(proc, fragment)
    assert not (tmp_path / "run").exists()


def test_binary_config_and_missing_files(tmp_path):
    path = tmp_path / "bin.yaml"
    path.write_bytes(bytes(range(256)))
    assert_clean_error(main_cli("evolve", "--config", path, "--out", tmp_path / "r"), "UTF-8")
    assert_clean_error(main_cli("evolve", "--config", tmp_path / "nope.yaml", "--out",
                                tmp_path / "r"), "cannot read config")
    assert_clean_error(run_cli("replay", tmp_path / "nope.yaml"), "cannot read genome file")


@pytest.mark.parametrize("args, fragment", [
    (["evolve", "--segments", "0", "--out", "X"], "body.segments must be in [1, 64]"),
    (["evolve", "--segments", "1000000", "--out", "X"], "body.segments"),
    (["evolve", "--population", "1000000000", "--out", "X"], "ga.population"),
    (["evolve", "--workers", "0", "--out", "X"], "--workers must be in"),
    (["evolve", "--segments", "two", "--out", "X"], "invalid int value"),
    (["evolve"], "needs --out"),
    (["replay", "g.yaml", "--seconds", "nan"], "a time must be in"),
    (["serve", "--fps", "1000"], "--fps must be in [5, 60]"),
    (["frobnicate"], "invalid choice"),
])
def test_bad_flags_are_one_line_exit_2(args, fragment):
    assert_clean_error(main_cli(*args), fragment)


def test_bad_genome_files_are_one_line_exit_2(evolved, tmp_path):
    out, _ = evolved
    good = (out / "best.yaml").read_text()
    cases = {
        "wrong shape": (good.replace("segments: 2\n", "segments: 3\n", 1), "weights must be"),
        "bad weight": (good.replace("weights:\n- [", "weights:\n- [5, ", 1), "row 0"),
        "nan state": (good.replace("initial_state:\n- [", "initial_state:\n- [.nan, ", 1), "row 0"),
        "unknown key": (good + "colour: red\n", "unknown key"),
        "not yaml": ("{{{{", "not valid YAML"),
        "huge segments": (good.replace("segments: 2\n", "segments: 1000000\n", 1), "[1, 64]"),
    }
    for name, (text, fragment) in cases.items():
        path = tmp_path / f"{name.replace(' ', '_')}.yaml"
        path.write_text(text)
        assert_clean_error(main_cli("replay", path), fragment)
