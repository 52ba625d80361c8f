"""Settings changed mid-run, on the record: changes.jsonl, the stretch column, each stretch's
best kept, a stop and a resume that keep them, and the commands that read them."""

from __future__ import annotations

import json
import re
import signal
import subprocess
import sys

import pytest
import yaml
from conftest import ROOT, free_port, main_cli, wait_until

from creepture_lab import (
    Evolution,
    LabConfig,
    SavedGenome,
    load_genome,
    read_changes,
    read_history,
    simulate,
    stretch_file,
)
from creepture_lab.runs.evaluation import LocalEvaluator

SMALL = LabConfig().with_overrides({"body.segments": 2, "fitness.seconds": 3.0,
                                    "ga.population": 16, "ga.elites": 4,
                                    "ga.generations": 12})


def evolve_with_changes(out, stop_after: int | None = None):
    """3 generations, a change that lowers fitness (a shorter window), 2 more, a change of
    a GA setting only, 2 more."""
    plan = [(3, {"fitness.seconds": 1.0}, "lab"), (2, {"ga.mutation_rate": 0.2}, "cli"),
            (2, {}, "")]
    with Evolution(SMALL, LocalEvaluator(), out) as run:
        done = 0
        for generations, change, source in plan:
            for _ in range(generations):
                run.step()
                done += 1
                if done == stop_after:
                    return run
            if change:
                run.set_config(run.config.with_overrides(change), source)
        return run


def test_every_change_is_recorded_with_its_generation_old_and_new_values_and_source(tmp_path):
    run = evolve_with_changes(tmp_path / "run")
    changes = read_changes(tmp_path / "run")
    assert [(c.generation, c.key, c.old, c.new, c.source, c.stretch) for c in changes] == [
        (4, "fitness.seconds", 3.0, 1.0, "lab", 2), (6, "ga.mutation_rate", 0.05, 0.2, "cli", 3)]
    assert [r.stretch for r in read_history(tmp_path / "run" / "history.csv")] == \
        [1, 1, 1, 2, 2, 3, 3]
    assert run.changes == changes


def test_a_change_that_lowers_fitness_loses_no_best_and_each_stretch_replays(tmp_path):
    out = tmp_path / "run"
    run = evolve_with_changes(out)
    first = run.stretches[1].best
    assert max(run.stretches[k].best.fitness for k in (2, 3)) < first.fitness
    best = load_genome(out / "best.yaml")
    assert best.result["fitness"] == first.fitness and best.result["stretch"] == 1
    for k in (1, 2, 3):
        saved = load_genome(out / stretch_file(k))
        assert saved.result["stretch"] == k
        replayed = simulate([saved.genome], saved.config)[0]
        assert replayed.fitness == saved.result["fitness"], k
    # stretch 3 changed a GA setting only: its best is stretch 2's, scored as it was there
    assert load_genome(out / stretch_file(3)).config.fitness.seconds == 1.0


def test_a_run_without_changes_writes_what_it_always_did(tmp_path):
    with Evolution(SMALL.with_value("ga.generations", 3), LocalEvaluator(),
                   tmp_path / "run") as run:
        run.run()
    assert not (tmp_path / "run" / "changes.jsonl").exists()
    assert not (tmp_path / "run" / "bests").exists()
    assert load_genome(tmp_path / "run" / "best.yaml").result["stretch"] == 1


def test_resume_after_a_stop_equals_the_uninterrupted_run_changes_included(tmp_path):
    whole = evolve_with_changes(tmp_path / "whole")
    evolve_with_changes(tmp_path / "cut", stop_after=5)
    with Evolution.resume(tmp_path / "cut", LocalEvaluator()) as run:
        assert run.stretch == 2 and run.generation == 5
        run.set_config(run.config.with_value("ga.mutation_rate", 0.2), "cli")
        run.step()
        run.step()
    assert (tmp_path / "cut" / "best.yaml").read_text() == \
        (tmp_path / "whole" / "best.yaml").read_text()
    for k in (1, 2, 3):
        assert (tmp_path / "cut" / stretch_file(k)).read_text() == \
            (tmp_path / "whole" / stretch_file(k)).read_text()
    assert [r.best_fitness for r in read_history(tmp_path / "cut" / "history.csv")] == \
        [r.best_fitness for r in whole.history]
    assert read_changes(tmp_path / "cut") == read_changes(tmp_path / "whole")


def test_a_change_made_after_the_last_generation_is_in_force_on_resume(tmp_path):
    out = tmp_path / "run"
    with Evolution(SMALL, LocalEvaluator(), out) as run:
        run.step()
        run.set_config(run.config.with_value("cpg.tau", 0.8))  # then the lab is stopped
    with Evolution.resume(out, LocalEvaluator()) as run:
        assert run.config.cpg.tau == 0.8 and run.stretch == 2
        run.step()
    assert read_history(out / "history.csv")[-1].stretch == 2
    assert [c.key for c in read_changes(out)] == ["cpg.tau"]  # not recorded twice


def test_a_hand_edited_config_is_still_refused_on_resume(tmp_path):
    out = tmp_path / "run"
    with Evolution(SMALL, LocalEvaluator(), out) as run:
        run.step()
        run.set_config(run.config.with_value("cpg.tau", 0.8))
    (out / "config.yaml").write_text((out / "config.yaml").read_text().replace(
        "beta: 5.5", "beta: 4.5"))
    with pytest.raises(Exception, match="refusing to mix runs"):
        Evolution.resume(out, LocalEvaluator())


def test_replay_reads_the_log_and_replays_a_stretchs_best(tmp_path):
    out = tmp_path / "run"
    evolve_with_changes(out)
    proc = main_cli("replay", out, "--stretch", 2, "--seconds", 1)
    assert proc.returncode == 0, proc.stderr
    assert "(identical)" in proc.stdout
    assert "this genome is the best of stretch 2" in proc.stdout
    assert "g4 fitness.seconds 3 -> 1 (lab), stretch 2" in proc.stdout
    proc = main_cli("replay", out, "--json", "--seconds", 1)
    assert [c["key"] for c in json.loads(proc.stdout)["changes"]] == ["fitness.seconds",
                                                                      "ga.mutation_rate"]
    proc = main_cli("replay", out, "--stretch", 9)
    assert proc.returncode == 2 and "has no best of stretch 9 (its stretches: 1, 2, 3" \
        in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


def test_a_genome_file_names_its_stretch_and_old_files_still_load(tmp_path):
    out = tmp_path / "run"
    evolve_with_changes(out)
    data = yaml.safe_load((out / "best.yaml").read_text())
    assert data["result"]["stretch"] == 1
    del data["result"]["stretch"]  # a file from before stretches
    assert SavedGenome.from_yaml(yaml.safe_dump(data)).result.get("stretch") is None


def test_the_runs_table_describes_one_creature_and_shows_no_nan(tmp_path):
    from creepture_lab.lab.runs_table import Row, table

    content = table([Row("run-001", "empty", "0/150", None, None, SMALL),
                     Row("run-002", "stopped", "7/12", 1.5, 2.25, SMALL, 3)])
    assert "nan" not in content
    assert "–" in content and "1.50" in content and "2.25" in content
    assert "2 changes of settings" in content and "1 change of" not in content
    assert 'data-keep="runs-settings"' in content  # the page keeps it open across redraws


SERVE_CONFIG = "body: {segments: 2}\nga: {population: 16, elites: 4}\nfitness: {seconds: 2}\n"


def test_serve_prints_a_command_that_continues_the_same_run_at_the_next_generation(tmp_path):
    """A stop mid-run, with a change of settings waiting for the next generation: the
    command serve prints continues that run, under the changed settings, from where it was."""
    config = tmp_path / "small.yaml"
    config.write_text(SERVE_CONFIG)
    out = tmp_path / "lab"
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "creepture_lab", "serve", "--port",
                             str(port), "--out", str(out), "--config", str(config),
                             "--workers", "1", "--start"], cwd=ROOT, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    run = out / "run-001"
    wait_until(lambda: len(read_history(run / "history.csv")) >= 2, 120, what="the run going")
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    stopped_at = len(read_history(run / "history.csv"))
    line = err.strip().splitlines()[-1]
    command = re.search(r"continue it with: (creepture-lab serve .*)$", line)
    assert command, err
    assert f"--resume {run} --start --port {port}" in command.group(1)
    # a change made after the last generation (what the lab's engine does with one)
    with Evolution.resume(run, LocalEvaluator()) as ev:
        ev.set_config(ev.config.with_value("cpg.tau", 0.8))
    args = command.group(1).split()[1:]
    again = subprocess.Popen([sys.executable, "-m", "creepture_lab", *args], cwd=ROOT,
                             text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        first = next(line for line in again.stdout if "Creepture Lab at" in line)
        assert f"continuing {run} at generation {stopped_at + 1}" in first, first
        wait_until(lambda: len(read_history(run / "history.csv")) > stopped_at, 120,
                   what="the next generation")
    finally:
        again.send_signal(signal.SIGINT)
        again.communicate(timeout=60)
    rows = read_history(run / "history.csv")
    assert [r.generation for r in rows] == list(range(1, len(rows) + 1))
    assert rows[stopped_at].stretch == 2 and rows[stopped_at - 1].stretch == 1
    assert LabConfig.from_yaml((run / "config.yaml").read_text()).cpg.tau == 0.8
    assert sorted(p.name for p in out.iterdir()) == ["run-001"]  # no new, empty run


def test_a_run_stopped_before_its_first_generation_is_started_again_as_printed(tmp_path):
    from creepture_lab.lab.server import continue_line

    with Evolution(SMALL, LocalEvaluator(), tmp_path / "lab" / "run-001") as run:
        line = continue_line(run, running=False, port=8080)
    assert line.endswith(f"start it with: creepture-lab serve --out {tmp_path / 'lab'}")
    assert "--resume" not in line  # which would refuse a run with no checkpoint
