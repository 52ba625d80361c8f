"""The package as a library: only its public names, end to end; the faces (CLI, lab) use
nothing else of the engine; docs/api.md is what the docstrings say."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT

import creepture_lab as cl

FACES = [ROOT / "creepture_lab" / "cli.py", *sorted((ROOT / "creepture_lab" / "lab").glob("*.py"))]


@cl.register_fitness("test_com_speed")
def com_speed(trial: cl.Trial) -> float:
    com = trial.centre_of_mass()
    return float((com[-1, 0] - com[0, 0]) / trial.seconds - trial.heights().mean())


def test_every_public_name_is_exported_and_documented():
    assert len(set(cl.__all__)) == len(cl.__all__)
    for name in cl.__all__:
        obj = getattr(cl, name)
        if callable(obj):
            assert (obj.__doc__ or "").strip(), f"{name} has no docstring"


def test_a_tiny_evolution_a_replay_and_a_custom_fitness_through_the_public_api(tmp_path):
    config = cl.load_config("paper").with_overrides(
        {"body.segments": 2, "ga.population": 12, "ga.elites": 3, "ga.generations": 3})
    seen = []
    with cl.Evolution(config, cl.LocalEvaluator(), tmp_path / "run") as run:
        run.run(on_generation=seen.append)
    assert [s.generation for s in seen] == [1, 2, 3]
    saved = cl.load_genome(tmp_path / "run" / "best.yaml")
    replay = cl.simulate([saved.genome], saved.config, times=(20.0,))[0]
    assert replay.fitness == saved.result["fitness"]  # bit for bit
    assert cl.read_history(tmp_path / "run" / "history.csv") == list(run.history)

    custom = config.with_value("fitness.measure", "test_com_speed")
    assert "test_com_speed" in cl.fitness_measures()
    results = cl.simulate([saved.genome, cl.Genome.random(2, np.random.default_rng(1))],
                          custom, record=True)
    for r in results:
        com = (r.frames[:1201, :, :2] * (cl.Layout.of(custom.body).masses /
               cl.Layout.of(custom.body).masses.sum())[None, :, None]).sum(axis=1)
        expected = (com[-1, 0] - com[0, 0]) / 20.0 - com[:, 1].mean()
        assert r.fitness == pytest.approx(expected, rel=1e-12)
    ga = cl.GeneticAlgorithm(custom.with_overrides({"ga.population": 6, "ga.elites": 2}))
    asked = ga.ask()
    ga.tell([r.fitness for r in cl.simulate(asked, custom)])
    assert ga.best is not None and len(ga.lineage.parent) == 6


def test_a_measure_the_workers_cannot_find_is_one_clear_line(tmp_path):
    config = cl.LabConfig().with_overrides({"body.segments": 2,
                                            "fitness.measure": "nowhere_to_be_found"})
    with pytest.raises(cl.ConfigError, match="fitness.measure 'nowhere_to_be_found' is not "
                       "registered in this process"):
        cl.simulate([cl.Genome.random(2, np.random.default_rng(0))], config)
    # registered only in this test process: the worker processes do not know it
    registered_here = config.with_value("fitness.measure", "test_com_speed")
    with cl.ProcessEvaluator(1) as ev, pytest.raises(cl.ConfigError, match="not registered"):
        ev.evaluate([cl.Genome.random(2, np.random.default_rng(0))], registered_here)
    bad_plugin = config.with_overrides({"fitness.plugin": "no_such_module_anywhere"})
    with pytest.raises(cl.ConfigError, match="cannot be imported here"):
        cl.simulate([cl.Genome.random(2, np.random.default_rng(0))], bad_plugin)
    path = tmp_path / "c.yaml"
    path.write_text("fitness: {measure: nowhere_to_be_found}\n")
    proc = subprocess.run([sys.executable, "-m", "creepture_lab", "evolve", "--config",
                           str(path), "--out", str(tmp_path / "x")], capture_output=True,
                          text=True, cwd=ROOT)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and "not registered" in \
        proc.stderr


def _imports(path: Path) -> list[tuple[str, list[str]]]:
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            module = "." * node.level + (node.module or "")
            out.append((module, [a.name for a in node.names]))
        elif isinstance(node, ast.Import):
            out += [(a.name, []) for a in node.names]
    return out


@pytest.mark.parametrize("face", FACES, ids=lambda p: p.name)
def test_the_faces_use_only_the_public_api(face):
    in_lab = face.parent.name == "lab"
    for module, names in _imports(face):
        if module.startswith("creepture_lab") and module != "creepture_lab":
            assert module.startswith("creepture_lab.lab"), (face.name, module)
        if not module.startswith("."):
            continue
        package = module.lstrip(".")
        up = len(module) - len(package)
        if (in_lab and up == 2 and not package) or (not in_lab and up == 1 and not package):
            private = [n for n in names if n not in cl.__all__]
            assert not private, (face.name, private)  # only names from creepture_lab.__all__
        elif in_lab and up == 1:
            continue  # the lab's own modules
        elif not in_lab and up == 1 and package.startswith("lab"):
            continue  # the CLI starts the lab
        else:
            raise AssertionError(f"{face.name} imports {module}: use the public API")


def test_the_api_page_is_generated_from_the_docstrings():
    proc = subprocess.run([sys.executable, "docs/make_api.py", "--check"], cwd=ROOT)
    assert proc.returncode == 0, "docs/api.md is stale: run python docs/make_api.py"
