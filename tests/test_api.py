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


PACKAGE = ROOT / "creepture_lab"
# The arrows of docs/architecture.md: each room and the rooms it may import. The faces (the
# CLI and the lab) use only the public API (creepture_lab.__all__), the CLI also the lab.
ROOMS = {"model": {"model"}, "search": {"model", "search"},
         "runs": {"model", "search", "runs"},
         "workflows": {"model", "search", "runs", "workflows"},
         "cli": {"cli", "lab"}, "lab": {"lab"}}
FACES = ("cli", "lab")
SHARED = {"errors"}  # the package's errors, which every room raises


def _module(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path) -> list[tuple[str, list[str]]]:
    """(absolute module, names) of each import of the package in a module."""
    package = _module(path) if path.name == "__init__.py" else _module(path).rsplit(".", 1)[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                module = ".".join([*base, *([node.module] if node.module else [])])
            else:
                module = node.module or ""
            out.append((module, [a.name for a in node.names]))
        elif isinstance(node, ast.Import):
            out += [(a.name, []) for a in node.names]
    return [(m, n) for m, n in out if m == "creepture_lab" or m.startswith("creepture_lab.")]


def _room(module: str) -> str:
    """creepture_lab.model.config -> model; creepture_lab.errors -> errors; the package
    itself (its public API) -> ''."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def arrow_faults(path: Path) -> list[str]:
    """Each import of a module that crosses the house's arrows, said in a line."""
    room = _room(_module(path))
    if room not in ROOMS:
        return []  # the package's own __init__ and __main__, and errors
    faults = []
    for module, names in _imports(path):
        target = _room(module)
        if not target:  # the public API: for the faces (and the version, for anyone)
            private = [n for n in names if n not in cl.__all__ or
                       (room not in FACES and n != "__version__")]
            if private:
                faults.append(f"{_module(path)} imports {private} from creepture_lab")
            continue
        if target not in SHARED | ROOMS[room]:
            faults.append(f"{_module(path)} ({room}) imports {module}: not a room it may use")
    return faults


MODULES = sorted(PACKAGE.rglob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_every_import_follows_the_houses_arrows(path):
    assert not arrow_faults(path)


def test_every_module_is_in_a_room_and_the_arrow_rule_can_fail(tmp_path):
    loose = [p.relative_to(PACKAGE) for p in PACKAGE.glob("*.py")]
    assert sorted(map(str, loose)) == ["__init__.py", "__main__.py", "errors.py"]
    assert {p.name for p in PACKAGE.iterdir() if p.is_dir() and p.name != "__pycache__"} == \
        set(ROOMS) | {"web_assets"}  # the page's assets: data, not a room
    # a deliberately wrong import, as the model reaching for the run machinery, is caught
    wrong = PACKAGE / "model" / "cpg.py"
    text = wrong.read_text()
    try:
        wrong.write_text(text + "\nfrom ..runs import run  # noqa\n")
        assert arrow_faults(wrong) == ["creepture_lab.model.cpg (model) imports "
                                       "creepture_lab.runs: not a room it may use"]
        wrong.write_text(text + "\nfrom .. import Evolution  # noqa\n")
        assert arrow_faults(wrong) == ["creepture_lab.model.cpg imports ['Evolution'] from "
                                       "creepture_lab"]
    finally:
        wrong.write_text(text)


def test_pyproject_finds_the_packages():
    import tomllib

    from setuptools import find_packages

    setup = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert set(setup["packages"]) == {"find"}  # found, not a hand-kept list
    found = set(find_packages(str(ROOT), **setup["packages"]["find"]))
    assert found == {_module(p) for p in PACKAGE.rglob("__init__.py")}


def test_the_api_page_is_generated_from_the_docstrings():
    proc = subprocess.run([sys.executable, "docs/make_api.py", "--check"], cwd=ROOT)
    assert proc.returncode == 0, "docs/api.md is stale: run python docs/make_api.py"
