"""The paper's experiment at a tiny size: table structure, replay agreement, resume."""

import csv
import io
import json

import pytest
from conftest import run_cli

from creepture_lab.errors import RunError
from creepture_lab.model.config import LabConfig
from creepture_lab.runs.evaluation import LocalEvaluator
from creepture_lab.workflows.experiment import PAPER_TABLE3, run_experiment, run_seed

ARGS = ["experiment", "--segments", "2", "--runs", "1", "--generations", "3",
        "--population", "10", "--elites", "3", "--seed", "9", "--workers", "1"]


def test_tiny_experiment_tables_match_replay_and_resume(tmp_path):
    out = tmp_path / "exp"
    proc = run_cli(*ARGS, "--out", out)
    assert proc.returncode == 0, proc.stderr
    assert "| 2 | 1 |" in proc.stdout and "| 58 | 122 | 185 |" in proc.stdout

    with open(out / "table3.csv") as f:
        table = list(csv.DictReader(f))
    assert [r["segments"] for r in table] == ["2"]
    assert list(table[0]) == ["segments", "runs", "d20_mean", "d20_sd", "d40_mean", "d40_sd",
                              "d60_mean", "d60_sd", "paper_d20", "paper_d40", "paper_d60"]
    assert (table[0]["paper_d20"], table[0]["paper_d60"]) == ("58", "185")
    with open(out / "runs.csv") as f:
        runs = list(csv.DictReader(f))
    assert len(runs) == 1 and int(runs[0]["seed"]) == run_seed(9, 2, 1)

    best = out / "segments-2" / "run-1" / "best.yaml"
    replay = json.loads(run_cli("replay", best, "--json").stdout)
    for t in ("20", "40", "60"):
        assert float(runs[0][f"d{t}"]) == replay["distance"][t]
        assert float(table[0][f"d{t}_mean"]) == float(f"{replay['distance'][t]:.6g}")
    assert (out / "table3.md").read_text().count("|") > 10
    assert (out / "table3.png").read_bytes()[:4] == b"\x89PNG"

    done = out / "segments-2" / "run-1" / "replay.json"
    stamp = done.stat().st_mtime_ns
    again = run_cli(*ARGS, "--out", out)
    assert again.returncode == 0 and "done earlier" in again.stderr
    assert done.stat().st_mtime_ns == stamp  # a finished run is not redone


def test_seeds_are_distinct_and_stable():
    seeds = {run_seed(2014, s, r) for s in PAPER_TABLE3 for r in (1, 2, 3)}
    assert len(seeds) == 12 and run_seed(2014, 2, 1) == run_seed(2014, 2, 1)


def test_an_experiment_grows_by_segment_counts_and_refuses_another_config(tmp_path):
    out = tmp_path / "exp"
    assert run_cli(*ARGS, "--out", out).returncode == 0
    three = [a if a != "2" else "3" for a in ARGS]  # --segments 3
    grown = run_cli(*three, "--out", out)
    assert grown.returncode == 0, grown.stderr
    with open(out / "runs.csv") as f:
        assert [r["segments"] for r in csv.DictReader(f)] == ["2", "3"]  # 2 is kept
    assert json.loads((out / "experiment.json").read_text())["segments"] == [2, 3]
    assert "| 2 | 1 |" in grown.stdout and "| 3 | 1 |" in grown.stdout

    before = (out / "runs.csv").read_text()
    other = tmp_path / "other.yaml"
    other.write_text("fitness: {seconds: 30.0}\n")
    reseeded = [a if a != "9" else "10" for a in ARGS]  # --seed 10
    for args, says in (([*ARGS, "--config", other], "fitness.seconds = 20.0, not 30.0"),
                       (reseeded, "--seed 9, not 10")):
        refused = run_cli(*args, "--out", out)
        assert refused.returncode == 2
        assert refused.stderr.strip().splitlines() == \
            [f"error: {out} holds an experiment with {says}; give a new --out"]
    assert (out / "runs.csv").read_text() == before


class StopsAtThreeSegments(LocalEvaluator):
    """Fails the first evaluation of a 3-segment genome, as a stopped experiment would."""

    def evaluate(self, genomes, config, progress=None):
        if config.body.segments == 3:
            raise RunError("stopped")
        return super().evaluate(genomes, config, progress)


def test_an_experiment_stopped_part_way_has_the_tables_of_the_runs_that_finished(tmp_path):
    config = LabConfig().with_overrides({"ga.generations": 2, "ga.population": 8,
                                         "ga.elites": 2})
    with pytest.raises(RunError):
        run_experiment(config, [2, 3], 1, 9, StopsAtThreeSegments(), tmp_path, io.StringIO())
    with open(tmp_path / "runs.csv") as f:
        assert [(r["segments"], r["run"]) for r in csv.DictReader(f)] == [("2", "1")]
    assert "| 2 | 1 |" in (tmp_path / "table3.md").read_text()


def test_an_experiment_recorded_before_the_wave_genes_grows_under_todays_defaults(tmp_path):
    from conftest import ROOT

    from creepture_lab.model.config import load_config
    from creepture_lab.workflows.experiment import _earlier_segments

    pilot = ROOT / "docs/results/portable/pilot-robust"
    out = tmp_path / "robust-60s"
    out.mkdir()
    (out / "experiment.json").write_text((pilot / "robust-60s/experiment.json").read_text())
    config = load_config(str(pilot / "robust-60s.yaml")).with_overrides(
        {"ga.generations": 60, "body.engine": "box2d"})  # as pilot.sh gives them
    assert config.genome.wave_states == "alternate"  # today's default; the record: linear
    assert _earlier_segments(out, config, 3001) == [2]  # direct genes: it does not matter
    with pytest.raises(RunError, match="genome.encoding = 'direct', not 'wave'"):
        _earlier_segments(out, config.with_value("genome.encoding", "wave"), 3001)
