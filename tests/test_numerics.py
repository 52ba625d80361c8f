"""Portable numerics (docs/numerics.md): the lab's own arithmetic gives the same bits on any
machine, and the processes the package starts pin libm, so a genome evaluates to the same
bits under every switch that changes a CPU-dispatched kernel on this machine; native
numerics (the files made before) do not."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import subprocess
import sys
from decimal import Decimal, localcontext
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, run_cli

from creepture_lab.model import numerics as nm
from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import SavedGenome
from creepture_lab.runs.pinning import MARK, can_pin, pinned_environ, unpinned_environ

REFERENCE = ROOT / "tests" / "data" / "box2d-reference.json"  # the original program's 400


def test_portable_functions_agree_with_libm_to_a_few_ulp():
    x = np.linspace(-700, 700, 200_001)
    assert np.max(np.abs(nm.portable_exp(x) / np.exp(x) - 1)) < 1e-15
    for reach in (0.09, 3.0, 1e4):  # the settle passes' small angles, and the table's path
        a = np.linspace(-reach, reach, 100_001)
        s, c = nm.portable_sincos(a)
        assert np.max(np.abs(s - np.sin(a))) < 5e-16 and np.max(np.abs(c - np.cos(a))) < 5e-16
    t = np.linspace(-20, 20, 10_001)
    assert np.max(np.abs(nm.portable_tanh(t) - np.tanh(t))) < 5e-16
    # the clamp: beyond e^709 a finite value, below e^-708 the smallest it gives; nan stays
    out = nm.portable_exp(np.array([-1e9, 0.0, 1e9, np.nan]))
    assert out[1] == 1.0 and 0 < out[0] < 1e-300 and np.isfinite(out[2]) and np.isnan(out[3])
    assert nm.PORTABLE.scalar_exp(-1 / 60 / 0.2) == pytest.approx(math.exp(-1 / 60 / 0.2),
                                                                   rel=1e-15)


def test_the_exp_table_is_two_to_each_power_taken_one_by_one():
    # the table is a running product (fast at import); each entry, rounded, is 2^(j/2048)
    with localcontext() as ctx:
        ctx.prec = 60
        want = [float(Decimal(2) ** (Decimal(j) / nm.EXP_TABLE)) for j in range(nm.EXP_TABLE)]
    assert np.array_equal(nm._EXP_BITS, np.array(want).view(np.int64))


def test_the_descriptors_hann_window_takes_the_portable_cosine():
    from creepture_lab.model.descriptors import hann
    for ticks in (2, 601, 1201):
        window = hann(ticks, nm.PORTABLE)
        assert np.allclose(window, np.hanning(ticks), rtol=0, atol=2.3e-16)
        n = np.arange(1 - ticks, ticks, 2)
        assert np.array_equal(window, 0.5 + 0.5 * nm.portable_sincos(np.pi * n / (ticks - 1))[1])
    assert np.array_equal(hann(1201), np.hanning(1201))  # native: numpy's, as before


def test_the_sums_are_added_in_the_documented_order():
    # tree order: (a0 + a2) + (a1 + a3); in sequence the 1s would be lost against 1e16
    terms = np.array([1e16, 1.0, -1e16, 1.0])
    assert float(nm.tree_sum(terms)) == 2.0 and sum(terms.tolist()) == 0.0 + 1.0
    assert nm.PORTABLE.total([1e16, 1.0, -1e16]) == 1.0  # fsum: correctly rounded
    rng = np.random.default_rng(5)
    for num in (2, 3, 8, 13):  # odd counts too
        w = rng.integers(-1, 2, (7, num, num)).astype(np.float64)
        u = rng.uniform(-3, 3, (2, 7, num))
        got = np.empty((2, 7, num))
        nm.PORTABLE.coupler(w)(u, got)
        want = nm.tree_sum(w.transpose(2, 0, 1)[:, None] * u.transpose(2, 0, 1)[..., None])
        assert np.array_equal(got, want)
        assert np.allclose(got, np.einsum("bij,kbj->kbi", w, u), rtol=0, atol=1e-13)


def test_new_configs_are_portable_and_old_files_keep_native():
    assert LabConfig().world.numerics == "portable"
    partial = LabConfig.from_dict({"world": {"terrain": "rough", "rough_amplitude": 0.5}})
    assert partial.world.numerics == "portable"  # a user's config: new work
    saved = SavedGenome.from_yaml(
        (ROOT / "docs/results/box2d-original/segments-2/run-3/best.yaml").read_text())
    assert saved.config.world.numerics == "native" and saved.machine == {}
    # and a file written now says what it is, and where it was made
    again = SavedGenome.from_yaml(SavedGenome(saved.genome, LabConfig(
        body=saved.config.body), saved.result, machine=nm.machine()).to_yaml())
    assert again.config.world.numerics == "portable" and again.machine == nm.machine()


def test_the_pin_is_added_and_removed_without_touching_a_users_tunables():
    env = {"GLIBC_TUNABLES": "glibc.malloc.check=3", "HOME": "/x"}
    pinned = pinned_environ(env)
    assert pinned["GLIBC_TUNABLES"] == f"glibc.malloc.check=3:{nm.LIBM_PIN}"
    assert nm.libm_pinned(pinned) == can_pin()
    assert unpinned_environ(pinned) == env
    users = {"GLIBC_TUNABLES": nm.LIBM_PIN}  # a pin the user set is theirs
    assert unpinned_environ(users) == users and pinned_environ(users) == users


# --- every dispatch switch of docs/numerics.md, in subprocesses ------------------------------
SWITCHES = {"plain": {}, "blas": {"OPENBLAS_CORETYPE": "Prescott"},
            "libm": {"GLIBC_TUNABLES": "glibc.cpu.hwcaps=-AVX2,-FMA"},
            "numpy": {"NPY_DISABLE_CPU_FEATURES": "X86_V3"}}
EVALUATE = """
import json, sys
import numpy as np
from creepture_lab import Genome, LabConfig, simulate
job = json.loads(sys.stdin.read())
out = {}
for engine in job["engines"]:
    for segments, group in job["genomes"].items():
        config = LabConfig.from_dict({"body": {"segments": int(segments), "engine": engine,
                                               "drive": job["drive"]},
                                      "world": {"numerics": job["numerics"]},
                                      "fitness": {"seconds": job["seconds"]}})
        genomes = [Genome(np.array(g["weights"]), np.array(g["initial_state"])) for g in group]
        out[f"{engine}/{segments}"] = [r.fitness.hex() for r in simulate(genomes, config)]
print(json.dumps(out))
"""


def _reference_sample(per_segments: int) -> dict[int, list[dict]]:
    sets = json.loads(REFERENCE.read_text())["sets"]
    return {s["segments"]: [{k: g[k] for k in ("weights", "initial_state")}
                            for g in s["genomes"][:per_segments]]
            for s in sets if s["segments"] in (2, 4, 5)}


def _evaluate_under(switch: dict[str, str], numerics: str, drive: str) -> dict[str, list[str]]:
    base = {k: v for k, v in os.environ.items() if k not in
            ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES", "GLIBC_TUNABLES", MARK)}
    env = {**base, **switch}
    env = pinned_environ(env) if numerics == "portable" else env  # as the package starts it
    engines = ["pymunk"] + (["box2d"] if _has_box2d() else [])
    job = {"engines": engines, "genomes": _reference_sample(3), "numerics": numerics,
           "drive": drive, "seconds": 5.0}
    proc = subprocess.run([sys.executable, "-c", EVALUATE], input=json.dumps(job), env=env,
                          capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def _has_box2d() -> bool:
    try:
        import Box2D  # noqa: F401
    except ImportError:
        return False
    return True


@pytest.mark.parametrize("drive", ["speed", "servo"])
def test_portable_results_are_the_same_bits_under_every_switch_and_native_ones_are_not(drive):
    portable = {name: _evaluate_under(s, "portable", drive) for name, s in SWITCHES.items()}
    for name, got in portable.items():
        assert got == portable["plain"], name
    native = {name: _evaluate_under(s, "native", drive) for name, s in SWITCHES.items()}
    moved = [name for name, got in native.items() if got != native["plain"]]
    assert moved, "no switch changed a native result: the test could not fail"


def test_replay_says_when_a_file_was_made_with_cpu_dependent_numerics(tmp_path):
    old = ROOT / "docs/results/box2d-original/segments-2/run-3/best.yaml"
    proc = run_cli("replay", old, "--seconds", "1")
    assert proc.returncode == 0, proc.stderr
    note = [line for line in proc.stderr.splitlines() if line.startswith("note:")]
    assert len(note) == 1 and "CPU-dependent numerics (native numerics)" in note[0] \
        and "a machine it does not record" in note[0]
    # a file made here with portable numerics, as the command makes it: no note
    out, config = tmp_path / "run", tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 1.0}\n")
    proc = run_cli("evolve", "--config", config, "--segments", "2", "--population", "6",
                   "--elites", "2", "--generations", "1", "--workers", "1", "--out", out)
    assert proc.returncode == 0, proc.stderr
    best = SavedGenome.from_yaml((out / "best.yaml").read_text())
    assert best.config.world.numerics == "portable"
    assert best.machine["libm"] == ("pinned" if can_pin() else "as the CPU picks")
    machines = (out / "machine.yaml").read_text()
    assert "from_generation: 1" in machines and best.machine["cpu"] in machines
    proc = run_cli("replay", out / "best.yaml")
    assert proc.returncode == 0 and "note:" not in proc.stderr, proc.stderr
    assert f"stored fitness: {best.result['fitness']!r}" in proc.stdout \
        and "DIFFERS" not in proc.stdout


# --- gaits that survive the last bit -------------------------------------------------------
def _gait() -> SavedGenome:
    return SavedGenome.from_yaml((ROOT / "tests/data/gait-2-segments.yaml").read_text())


def test_robust_fitness_is_the_worst_of_the_genome_and_its_jittered_copies():
    from creepture_lab.model.simulation import simulate

    saved = _gait()
    plain = LabConfig(body=saved.config.body, cpg=saved.config.cpg).with_value(
        "fitness.seconds", 5.0)
    robust = plain.with_overrides({"fitness.jitters": 3, "fitness.jitter": 1e-6})
    copies = saved.genome.jittered(1e-6, 3)
    assert copies == saved.genome.jittered(1e-6, 3)  # from the genome's own bits
    assert all(0 < np.abs(c.initial_state - saved.genome.initial_state).max() <= 1e-6
               for c in copies)
    each = simulate([saved.genome, *copies], plain)
    got = simulate([saved.genome], robust)[0]
    assert got.fitness == min(r.fitness for r in each)
    assert got.distance == each[0].distance and got.energy == each[0].energy
    # the median of 4 (quantile 0.5: sorted index 1) and the same in any batch position
    half = robust.with_value("fitness.jitter_quantile", 0.5)
    assert simulate([saved.genome], half)[0].fitness == sorted(r.fitness for r in each)[1]
    other = copies[0]
    assert simulate([other, saved.genome], robust)[1].fitness == got.fitness


def test_drawn_per_generation_the_copies_change_and_the_elites_are_scored_again(tmp_path):
    from creepture_lab.model.simulation import simulate
    from creepture_lab.runs.evaluation import LocalEvaluator
    from creepture_lab.runs.run import Evolution, read_history

    saved = _gait()
    seeded = saved.genome.jittered(1e-6, 3, seed=5)
    assert seeded != saved.genome.jittered(1e-6, 3)  # a seed moves the copies...
    assert seeded == saved.genome.jittered(1e-6, 3, seed=5)  # ...the same ones each time
    config = LabConfig().with_overrides({
        "body.segments": 2, "ga.population": 8, "ga.elites": 3, "ga.generations": 3,
        "ga.seed": 4, "fitness.seconds": 2.0, "fitness.jitters": 2, "fitness.jitter": 1e-6,
        "fitness.jitter_draw": "random"})
    with Evolution(config, LocalEvaluator(), tmp_path / "run") as run:
        for _ in range(3):
            run.step()
        best = run.best_yaml()
    rows = read_history(tmp_path / "run" / "history.csv")
    assert [r.evaluations for r in rows] == [8, 16, 24]  # the elites too, every generation
    kept = SavedGenome.from_yaml(best)
    drawn = kept.config.fitness
    assert (drawn.jitter_draw, drawn.jitters) == ("fixed", 2) and drawn.jitter_seed > 0
    # the best's file holds its generation's seed: it replays to its robust fitness
    assert simulate([kept.genome], kept.config)[0].fitness == kept.result["fitness"]
    fixed = config.with_value("fitness.jitter_draw", "fixed")
    with Evolution(fixed, LocalEvaluator()) as run:
        run.step()
        run.step()
        assert run.evaluations == 8 + 5  # fixed copies: the elites keep their fitness


def test_replay_jitter_reports_the_spread_the_python_api_gives(tmp_path):
    from creepture_lab import jitter_spread

    old = _gait()  # as a file made now: portable numerics
    saved = SavedGenome(old.genome, old.config.with_value("world.numerics", "portable"))
    path = tmp_path / "gait.yaml"
    path.write_text(saved.to_yaml())
    proc = run_cli("replay", path, "--seconds", "5", "--jitter", "1e-9", "--repeats", "4",
                   "--json")
    assert proc.returncode == 0, proc.stderr
    got = json.loads(proc.stdout)["jitter"]["5"]
    want = jitter_spread(saved.genome, saved.config, 1e-9, 4, (5.0,))[0]
    assert got == want.to_dict()  # the command's process and this one: the same bits
    assert got["low"] <= got["median"] <= got["high"] and got["width"] > 0
    text = run_cli("replay", path, "--seconds", "5", "--jitter", "1e-9", "--repeats", "4")
    assert "over 4 replays with initial states jittered by up to 1e-09:" in text.stdout
    assert "distance at 5 s: median" in text.stdout


@pytest.mark.parametrize("args, fragment", [
    (["--jitter", "0"], "--jitter must be a number in (0, 0.1]"),
    (["--jitter", "abc"], "--jitter must be a number in (0, 0.1]"),
    (["--jitter", "1e-9", "--repeats", "0"], "--repeats"),
])
def test_bad_jitter_arguments_are_one_line(args, fragment):
    from conftest import assert_clean_error, main_cli

    assert_clean_error(main_cli("replay", ROOT / "tests/data/gait-2-segments.yaml", *args),
                       fragment)


def test_bad_robust_fitness_settings_are_one_line(tmp_path):
    from conftest import assert_clean_error, main_cli

    for text, fragment in (("fitness: {jitters: 1000}", "fitness.jitters must be in [0, 100]"),
                           ("fitness: {jitter: 0}", "fitness.jitter must be in (0, 0.1]"),
                           ("fitness: {jitter_quantile: 0.9}", "fitness.jitter_quantile"),
                           ("world: {numerics: fast}", "world.numerics must be one of"),
                           ("fitness: {jitters: 2, jitter_draw: random}\n"
                            "search: {algorithm: cma-es}", "jitter_draw random draws"),
                           ("fitness: {jitter_draw: sometimes}", "fitness.jitter_draw")):
        bad = tmp_path / "bad.yaml"
        bad.write_text(text + "\n")
        assert_clean_error(main_cli("evolve", "--config", bad, "--out", tmp_path / "r"),
                           fragment)


def portable_bests() -> list[Path]:
    """The committed bests made with portable numerics, one per kind of run (the first in
    path order): each evaluation config the results hold, but one for all the seeds its
    drawn copies had (``fitness.jitter_seed``: which copies, drawn by the lab's own
    generator, not what computes them). All of them, under every switch:
    docs/measure/bests_under_switches.py (its record says 0 moved); all of them where they
    were made: test_committed_bests, -m slow."""
    seen: dict[object, Path] = {}
    for path in sorted((ROOT / "docs" / "results").rglob("best.yaml")):
        text = path.read_text()
        if "numerics: portable" not in text:  # the others need no parsing
            continue
        config = SavedGenome.from_yaml(text).config
        if config.world.numerics == "portable":
            kind = dataclasses.replace(config.fitness, jitter_seed=0)
            seen.setdefault((config.cpg, config.body, config.world, kind), path)
    return list(seen.values())


PORTABLE_BESTS = portable_bests()
# The bests evaluated under one config are simulated as one batch: a result does not depend
# on its batch (test_engine).
REPLAY = """
import json, sys
from creepture_lab import load_genome, simulate
groups = {}
for path in json.loads(sys.stdin.read()):
    saved = load_genome(path)
    groups.setdefault(saved.config.evaluation_key(), []).append((path, saved))
out = {}
for members in groups.values():
    results = simulate([saved.genome for _, saved in members], members[0][1].config)
    out |= {path: r.fitness.hex() for (path, _), r in zip(members, results)}
print(json.dumps(out))
"""


def replay_under_switches(paths: list[str], names: tuple[str, ...] = tuple(SWITCHES)
                          ) -> dict[str, list[str]]:
    """Each switch's name (of ``names``): the paths (relative to the repository) whose
    replay in a subprocess under it is not the stored fitness, bit for bit."""
    stored = {p: float(SavedGenome.from_yaml((ROOT / p).read_text()).result["fitness"]).hex()
              for p in paths}
    moved = {}
    for name in names:
        switch = SWITCHES[name]
        base = {k: v for k, v in os.environ.items() if k not in
                ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES", "GLIBC_TUNABLES", MARK)}
        proc = subprocess.run([sys.executable, "-c", REPLAY], input=json.dumps(paths),
                              env=pinned_environ({**base, **switch}), capture_output=True,
                              text=True, cwd=ROOT, timeout=1200)
        assert proc.returncode == 0, proc.stderr
        moved[name] = [p for p, h in json.loads(proc.stdout).items() if h != stored[p]]
    return moved


@pytest.mark.skipif(not PORTABLE_BESTS, reason="no committed best made with portable numerics")
# "plain" is where they were made: test_committed_bests replays them all there (-m slow).
@pytest.mark.parametrize("switch", [name for name in SWITCHES if name != "plain"])
def test_a_committed_portable_best_of_every_kind_replays_to_its_stored_bits_under_every_switch(
        switch):
    moved = replay_under_switches([str(p.relative_to(ROOT)) for p in PORTABLE_BESTS], (switch,))
    assert not any(moved.values()), moved
