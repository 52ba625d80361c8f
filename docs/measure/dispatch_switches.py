"""Which CPU-dispatched operation on the evaluation path changes a genome's fitness, and which
environment switch exposes it on this machine (docs/numerics.md).

Every measurement runs in a fresh subprocess whose environment carries one switch (OpenBLAS's
kernel choice, OpenBLAS's threads, glibc's hwcaps mask for its libm ifuncs, numpy's dispatch
mask), since each is read when its library loads. Each child reports:

- ``evaluate``: the fitness bits of a sample of genomes on both engines (20 of
  box2d-reference.json at a short window, plus a few committed bests at their own config);
- ``primitives``: outputs of each candidate operation alone on fixed inputs (numpy's exp, sin,
  cos, tanh, sum, matmul; libm's sin, cos, sincos, exp, pow, atan2 and the float32 sinf,
  cosf, sincosf, atan2f, sqrtf the engines import; the CPG network alone; the rough terrain;
  each engine stepped with fixed motor speeds);
- ``timing``: seconds for 50 evaluations (for the cost of pinning).

The parent compares every switch with the plain run and writes a small JSON summary.

    .venv/bin/python docs/measure/dispatch_switches.py [--seconds 5] [--per-set 5]
        [--timing-repeats 3] [--out docs/measure/results/dispatch_switches.json]
"""

from __future__ import annotations

import argparse
import ctypes
import ctypes.util
import glob
import hashlib
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
REFERENCE = Path("/work/shared/reference/box2d-reference.json")
BESTS = (
    "docs/results/pilots/never-stall-A-2014/segments-2/run-1/best.yaml",  # pymunk, flat
    "docs/results/pilots/rough-events/segments-4/run-1/best.yaml",  # pymunk, rough, feedback
    "docs/results/box2d-original/segments-2/run-3/best.yaml",  # box2d, flat
    "docs/results/pilots/rough-servo/segments-2/run-2/best.yaml",  # box2d, rough, servo (tanh)
)
ENGINES = ("pymunk", "box2d")
CONTROLLED = ("OPENBLAS_CORETYPE", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
              "GLIBC_TUNABLES", "NPY_DISABLE_CPU_FEATURES")
HWCAPS_OFF = "glibc.cpu.hwcaps=-AVX2,-FMA"
SWITCHES: dict[str, dict[str, str]] = {
    "plain": {},
    "plain (again)": {},
    "OPENBLAS_CORETYPE=Prescott": {"OPENBLAS_CORETYPE": "Prescott"},
    "OPENBLAS_CORETYPE=Nehalem": {"OPENBLAS_CORETYPE": "Nehalem"},
    "OPENBLAS_CORETYPE=Sandybridge": {"OPENBLAS_CORETYPE": "Sandybridge"},
    "OPENBLAS_CORETYPE=Haswell": {"OPENBLAS_CORETYPE": "Haswell"},
    "OPENBLAS_NUM_THREADS=1": {"OPENBLAS_NUM_THREADS": "1"},
    "OPENBLAS_NUM_THREADS=2": {"OPENBLAS_NUM_THREADS": "2"},
    "GLIBC_TUNABLES hwcaps=-AVX2,-FMA": {"GLIBC_TUNABLES": HWCAPS_OFF},
    "GLIBC_TUNABLES hwcaps=-FMA": {"GLIBC_TUNABLES": "glibc.cpu.hwcaps=-FMA"},
    "GLIBC_TUNABLES hwcaps=-AVX2": {"GLIBC_TUNABLES": "glibc.cpu.hwcaps=-AVX2"},
    "NPY_DISABLE_CPU_FEATURES=X86_V3": {"NPY_DISABLE_CPU_FEATURES": "X86_V3"},
    "NPY X86_V3 off + hwcaps off": {"NPY_DISABLE_CPU_FEATURES": "X86_V3",
                                    "GLIBC_TUNABLES": HWCAPS_OFF},
    "Prescott + NPY X86_V3 off": {"OPENBLAS_CORETYPE": "Prescott",
                                  "NPY_DISABLE_CPU_FEATURES": "X86_V3"},
    "Prescott + hwcaps off": {"OPENBLAS_CORETYPE": "Prescott", "GLIBC_TUNABLES": HWCAPS_OFF},
    "all three off": {"OPENBLAS_CORETYPE": "Prescott", "NPY_DISABLE_CPU_FEATURES": "X86_V3",
                      "GLIBC_TUNABLES": HWCAPS_OFF},
}
PINNED = {"GLIBC_TUNABLES": HWCAPS_OFF}
ALL_PINNED = SWITCHES["all three off"]


# --- inputs -------------------------------------------------------------------------------
def reference_genomes(per_set: int) -> list[tuple[int, object]]:
    from creepture_lab.model.genome import Genome

    data = json.loads(REFERENCE.read_text())
    out = []
    for s in data["sets"]:
        for g in s["genomes"][:per_set]:
            out.append((s["segments"], Genome(np.array(g["weights"]),
                                              np.array(g["initial_state"]))))
    return out


def fixed_rates(tick: int, joints: int) -> np.ndarray:
    """Motor speeds that need no dispatched operation: multiples of 144 rad/s."""
    k = np.arange(joints)
    return (144.0 * (((tick * (k + 1) + 3 * k) % 11) - 5)).reshape(1, -1)


def digest(a: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()[:16]


# --- child: what this process computes ----------------------------------------------------
def process_info() -> dict[str, object]:
    from numpy._core._multiarray_umath import __cpu_features__

    info: dict[str, object] = {k: os.environ.get(k) for k in CONTROLLED if k in os.environ}
    libs = glob.glob(os.path.join(os.path.dirname(np.__file__) + ".libs", "libscipy_openblas*"))
    if libs:
        blas = ctypes.CDLL(libs[0])
        name = blas.scipy_openblas_get_corename64_
        name.restype = ctypes.c_char_p
        info["openblas_core"] = name().decode()
        info["openblas_threads"] = blas.scipy_openblas_get_num_threads64_()
    info["numpy_X86_V3"] = bool(__cpu_features__.get("X86_V3"))
    return info


def libm_outputs(x: np.ndarray) -> dict[str, np.ndarray]:
    """The libm functions the engines import (nm -D --undefined-only), called through ctypes
    so they resolve exactly as the engines' calls do (glibc picks an ifunc variant per
    process at load time)."""
    m = ctypes.CDLL(ctypes.util.find_library("m"))
    d, f = ctypes.c_double, ctypes.c_float
    out: dict[str, np.ndarray] = {}
    for name in ("sin", "cos", "exp", "tan", "atan"):
        fn = getattr(m, name)
        fn.restype, fn.argtypes = d, [d]
        out[f"libm {name}"] = np.array([fn(v) for v in x.tolist()])
    pw = m.pow
    pw.restype, pw.argtypes = d, [d, d]
    out["libm pow"] = np.array([pw(abs(v) + 0.5, 1.7) for v in x.tolist()])
    at2 = m.atan2
    at2.restype, at2.argtypes = d, [d, d]
    out["libm atan2"] = np.array([at2(v, 1.3 - 0.2 * v) for v in x.tolist()])
    out["libm sincos"] = np.array(_sincos(m.sincos, d, x.tolist()))
    x32 = x.astype(np.float32)
    for name in ("sinf", "cosf", "sqrtf"):
        fn = getattr(m, name)
        fn.restype, fn.argtypes = f, [f]
        out[f"libm {name}"] = np.array([fn(abs(v) if name == "sqrtf" else v)
                                        for v in x32.tolist()], dtype=np.float32)
    at2f = m.atan2f
    at2f.restype, at2f.argtypes = f, [f, f]
    out["libm atan2f"] = np.array([at2f(v, 1.3 - 0.2 * v) for v in x32.tolist()],
                                  dtype=np.float32)
    out["libm sincosf"] = np.array(_sincos(m.sincosf, f, x32.tolist()), dtype=np.float32)
    return out


def _sincos(fn, kind, values):  # type: ignore[no-untyped-def]
    """libm's sincos (or sincosf) of each value, as (sin, cos) pairs."""
    fn.restype, fn.argtypes = None, [kind, ctypes.POINTER(kind), ctypes.POINTER(kind)]
    s, c = kind(), kind()
    pairs = []
    for v in values:
        fn(v, ctypes.byref(s), ctypes.byref(c))
        pairs.append((s.value, c.value))
    return pairs


def primitives(per_set: int) -> dict[str, np.ndarray]:
    from creepture_lab.model import physics
    from creepture_lab.model.config import LabConfig
    from creepture_lab.model.cpg import CPGBatch
    from creepture_lab.model.physics import _pymunk
    from creepture_lab.model.physics.layout import Layout

    rng = np.random.default_rng(12345)
    x = np.concatenate([np.linspace(-4.0, 4.0, 4001), rng.uniform(-20.0, 20.0, 4000)])
    out: dict[str, np.ndarray] = {}
    out["np.exp"] = np.exp(x)
    out["np.sin"] = np.sin(x)
    out["np.cos"] = np.cos(x)
    out["np.tanh"] = np.tanh(x)
    out["np.log"] = np.log(np.abs(x) + 0.1)
    out["np.hypot"] = np.hypot(x, x[::-1])
    out["np.maximum"] = np.maximum(x, 0.0)
    out["np.sqrt"] = np.sqrt(np.abs(x))
    out["np.divide"] = np.divide(2.0, np.abs(x) + 1.0)
    y = x[:8000] * x[:8000][::-1]
    out["np.sum rows of 2000 (pairwise)"] = y.reshape(4, 2000).sum(axis=-1)
    out["np.sum rows of 9"] = x[:7992].reshape(-1, 9).sum(axis=1)
    out["np.interp"] = np.interp(x, np.linspace(-25, 25, 101), np.arange(101.0) % 7 / 3.0)
    out["math.exp/sin/cos/tan"] = np.array([(math.exp(v), math.sin(v), math.cos(v),
                                             math.tan(v)) for v in x[:2000].tolist()])
    xl = np.concatenate([np.linspace(-4.0, 4.0, 10000), rng.uniform(-20.0, 20.0, 10000)])
    libm = libm_outputs(xl)
    out.update(libm)
    # numpy's loop against libm, value by value: which numpy ufunc is libm underneath
    for name in ("exp", "sin", "cos", "tan"):
        out[f"np.{name} == libm {name} (mask)"] = (getattr(np, name)(xl) ==
                                                   libm[f"libm {name}"]).astype(np.float64)
    # the CPG's coupling product, exactly as CPGBatch.coupling calls it, on the sample's
    # initial states; then the network alone for 1200 ticks (matmul + exp + Euler)
    base = LabConfig()
    genomes = reference_genomes(per_set)
    coupling, traces = [], []
    for segments in sorted({s for s, _ in genomes}):
        gs = [g for s, g in genomes if s == segments]
        w = np.stack([g.weights for g in gs])
        net = CPGBatch(w, np.stack([g.initial_state for g in gs]), base.cpg, base.world.step)
        prod = np.empty((2, len(gs), 1, net.num))
        np.matmul(net.state[0:2, :, None, :], net._wt, out=prod)
        coupling.append(prod.ravel())
        outs = [net.step()[0].copy() for _ in range(1200)]
        traces.append(np.stack(outs).reshape(1200, -1))
    out["cpg coupling matmul"] = np.concatenate(coupling)
    out["cpg network alone, 1200 ticks"] = np.concatenate(traces, axis=1)
    rough = base.with_value("world.terrain", "rough")
    terrain = physics.Terrain.of(rough.world, Layout.of(rough.body))
    out["terrain rough (np.sin @ weights)"] = terrain.ys
    # the engines alone, fixed motor speeds, 4 segments, 300 ticks
    four = base.with_value("body.segments", 4)
    for engine in ENGINES:
        cfg = four.with_value("body.engine", engine)
        world = physics.build(cfg, 1)
        states = []
        world.step()
        for tick in range(1, 301):
            world.set_rates(fixed_rates(tick, cfg.num))
            world.step()
            states.append(world.state())
        label = "pymunk world (with _settle passes)" if engine == "pymunk" else "box2d world"
        out[label] = np.stack(states).reshape(300, -1)
    # chipmunk alone: no settle passes (joint correction on from the start)
    from pymunk._chipmunk import lib

    layout = Layout.of(four.body)
    creature = _pymunk._Creature(layout, four.world, _pymunk._Plan.of(layout, four.world))
    creature.end_settling()
    rows = []
    for tick in range(300):
        for motor, rate in zip(creature.motors, fixed_rates(tick, four.num)[0].tolist()):
            lib.cpSimpleMotorSetRate(motor, rate)
        lib.cpSpaceStep(creature.pointer, four.world.step)
        for b in creature.bodies:
            p = lib.cpBodyGetPosition(b)
            rows.append((p.x, p.y, lib.cpBodyGetAngle(b)))
    out["chipmunk alone (cpSpaceStep)"] = np.array(rows).reshape(300, -1)
    return out


def evaluate(seconds: float, per_set: int) -> dict[str, str]:
    from creepture_lab.model.config import LabConfig
    from creepture_lab.model.genome import SavedGenome
    from creepture_lab.model.simulation import simulate

    fits: dict[str, str] = {}
    genomes = reference_genomes(per_set)
    base = LabConfig().with_value("fitness.seconds", seconds)
    for engine in ENGINES:
        for segments in sorted({s for s, _ in genomes}):
            idx = [i for i, (s, _) in enumerate(genomes) if s == segments]
            cfg = base.with_value("body.engine", engine).with_value("body.segments", segments)
            res = simulate([genomes[i][1] for i in idx], cfg)
            for i, r in zip(idx, res):
                fits[f"{engine} ref{i:02d} seg{segments}"] = float(r.fitness).hex()
    for path in BESTS:
        saved = SavedGenome.from_yaml((ROOT / path).read_text())
        r = simulate([saved.genome], saved.config)[0]
        fits[f"best {path.removeprefix('docs/results/').removesuffix('/best.yaml')}"
             f" ({saved.config.body.engine})"] = float(r.fitness).hex()
    return fits


def timing(count: int) -> dict[str, float]:
    from creepture_lab.model import physics
    from creepture_lab.model.config import LabConfig
    from creepture_lab.model.simulation import simulate

    genomes = [g for s, g in reference_genomes(count) if s == 4][:count]
    out = {}
    for engine in ENGINES:
        cfg = LabConfig().with_value("body.engine", engine).with_value("body.segments", 4)
        start = time.perf_counter()
        simulate(genomes, cfg)
        out[engine] = time.perf_counter() - start
        # the engine's bare steps (where its libm calls are), 50 creatures x 1200 ticks
        out[f"{engine} floor"] = physics.floor_seconds(cfg, count, cfg.fitness_ticks)
    # libm underneath numpy's float64 loops here: 10^6 values, best of 5
    x = np.linspace(-10.0, 10.0, 1_000_000)
    for name in ("sin", "exp"):
        fn = getattr(np, name)
        best = math.inf
        for _ in range(5):
            start = time.perf_counter()
            fn(x)
            best = min(best, time.perf_counter() - start)
        out[f"np.{name} 1e6"] = best
    return out


def open_loop_cases(seconds: float, per_set: int) -> list[tuple[str, object, list[object]]]:
    """(label, config, genomes): the reference sample per engine and segment count, and the
    flat, feedback-free, speed-driven bests (whose CPG runs open loop, apart from physics)."""
    from creepture_lab.model.config import LabConfig
    from creepture_lab.model.genome import SavedGenome

    genomes = reference_genomes(per_set)
    base = LabConfig().with_value("fitness.seconds", seconds)
    cases = []
    for engine in ENGINES:
        for segments in sorted({s for s, _ in genomes}):
            cfg = base.with_value("body.engine", engine).with_value("body.segments", segments)
            cases.append((f"{engine} seg{segments}", cfg,
                          [g for s, g in genomes if s == segments]))
    for path in BESTS:
        saved = SavedGenome.from_yaml((ROOT / path).read_text())
        c = saved.config
        if c.world.terrain == "flat" and c.cpg.feedback == "none" and c.body.drive == "speed":
            cases.append((f"best {path} ({c.body.engine})", c, [saved.genome]))
    return cases


def cpg_rates(seconds: float, per_set: int) -> dict[str, np.ndarray]:
    """Each case's motor speeds, tick by tick, from the CPG network alone."""
    from creepture_lab.model.cpg import CPGBatch

    out = {}
    for label, cfg, gs in open_loop_cases(seconds, per_set):
        net = CPGBatch(np.stack([g.weights for g in gs]), np.stack([g.initial_state for g in gs]),
                       cfg.cpg, cfg.world.step)
        out[label] = np.stack([net.step()[0].copy() for _ in range(cfg.fitness_ticks)])
    return out


def drive(rates: dict[str, np.ndarray], seconds: float, per_set: int) -> dict[str, str]:
    """The head's displacement of each case's creatures driven by given motor speeds: the
    engine's share of a difference, with the CPG's share held fixed (or the reverse)."""
    from creepture_lab.model import physics

    out = {}
    for label, cfg, gs in open_loop_cases(seconds, per_set):
        world = physics.build(cfg, len(gs))
        world.step()
        head = world.layout.head
        x0 = world.state()[:, head, 0]
        for r in rates[label]:
            world.set_rates(r)
            world.step()
        dx = world.state()[:, head, 0] - x0
        for k, v in enumerate(dx.tolist()):
            out[f"{label} #{k}"] = float(v).hex()
    return out


def _pool_job(per_set: int, path: str) -> dict[str, object]:
    prims = primitives(per_set)
    np.savez(path, **prims)
    return {"info": process_info(), "fits": evaluate(5.0, per_set)}


def pool_check(env: dict[str, str], per_set: int, path: str) -> dict[str, object]:
    """Set the switches in this running process's os.environ, then start the package's own
    worker pool (forkserver): does a worker pick them up?"""
    from creepture_lab.runs.evaluation import stop_pool, worker_pool

    before = libm_outputs(np.linspace(-4.0, 4.0, 200))["libm sin"]
    os.environ.update(env)
    after = libm_outputs(np.linspace(-4.0, 4.0, 200))["libm sin"]
    pool = worker_pool(1)
    try:
        result = pool.submit(_pool_job, per_set, path).result()
    finally:
        stop_pool(pool)
    result["this process's libm sin changed by setting os.environ late"] = \
        bool((before != after).any())
    return result


def child(args: argparse.Namespace) -> None:
    if args.child == "primitives":
        np.savez(args.npz, **primitives(args.per_set))
        result: object = {"info": process_info(), "fits": evaluate(args.seconds, args.per_set)}
    elif args.child == "rates":
        np.savez(args.npz, **cpg_rates(args.seconds, args.per_set))
        result = {}
    elif args.child == "drive":
        rates = dict(np.load(args.rates))
        result = drive(rates, args.seconds, args.per_set)
    elif args.child == "timing":
        result = timing(args.count)
    else:
        result = pool_check(json.loads(args.env), args.per_set, args.npz)
    print(json.dumps(result))


# --- parent -------------------------------------------------------------------------------
def clean_env(extra: dict[str, str]) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in CONTROLLED}
    env.update(extra)
    return env


def run_child(mode: str, extra: dict[str, str], args: argparse.Namespace, npz: str = "",
              more: tuple[str, ...] = ()) -> dict:
    cmd = [sys.executable, __file__, "--child", mode, "--seconds", str(args.seconds),
           "--per-set", str(args.per_set), "--npz", npz, *more]
    done = subprocess.run(cmd, env=clean_env(extra), capture_output=True, text=True,
                          cwd=ROOT, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def rel(a: float, b: float) -> float:
    if a == b:
        return 0.0
    if not (math.isfinite(a) and math.isfinite(b)):
        return math.inf
    return abs(a - b) / max(abs(a), abs(b))


def ulps(a: np.ndarray, b: np.ndarray) -> int:
    if a.dtype == np.float32:
        ia, ib = a.view(np.int32).astype(np.int64), b.view(np.int32).astype(np.int64)
    else:
        ia, ib = a.view(np.int64), b.view(np.int64)
    return int(np.abs(ia - ib).max()) if ia.size else 0


def compare_fits(fits: dict[str, str], plain: dict[str, str]) -> dict[str, object]:
    groups: dict[str, list[float]] = {}
    differ: dict[str, int] = {}
    total: dict[str, int] = {}
    for key, value in fits.items():
        engine = "box2d" if key.startswith("box2d") or "(box2d)" in key else "pymunk"
        group = ("best " if key.startswith("best") else "ref ") + engine
        a, b = float.fromhex(value), float.fromhex(plain[key])
        total[group] = total.get(group, 0) + 1
        differ[group] = differ.get(group, 0) + (a != b)
        groups.setdefault(group, []).append(rel(a, b))
    out: dict[str, object] = {g: {"differ": differ[g], "of": total[g], "max_rel": max(groups[g])}
                              for g in sorted(groups)}
    out["rel_per_best"] = {k: rel(float.fromhex(v), float.fromhex(plain[k]))
                           for k, v in fits.items() if k.startswith("best")}
    return out


def compare_prims(npz: str, plain: dict[str, np.ndarray]) -> dict[str, list[int]]:
    """Per primitive: [values that differ from plain, of how many, max ulps]; for a series
    (ticks first) also the first tick (1-based) that differs."""
    got = np.load(npz)
    out = {}
    for key in plain:
        a, b = got[key], plain[key]
        n = int((a != b).sum())
        row = [n, int(a.size), ulps(a, b) if n and "mask" not in key else 0]
        if a.ndim == 2 and n:
            row.append(int(np.flatnonzero((a != b).any(axis=1))[0]) + 1)
        out[key] = row
    return out


def parent(args: argparse.Namespace) -> None:
    tmp = Path(tempfile.mkdtemp(prefix="dispatch-"))
    runs = {}
    for name, extra in SWITCHES.items():
        npz = str(tmp / f"{len(runs)}.npz")
        runs[name] = (run_child("primitives", extra, args, npz), npz)
        print(f"{name}: {runs[name][0]['info']}", flush=True)
    plain_fits = runs["plain"][0]["fits"]
    plain_prims = dict(np.load(runs["plain"][1]))
    switches = {}
    for name, (res, npz) in runs.items():
        prims = compare_prims(npz, plain_prims)
        switches[name] = {
            "env": SWITCHES[name], "process": res["info"],
            "fitness": compare_fits(res["fits"], plain_fits),
            "primitives_differing": {k: v for k, v in prims.items() if v[0]},
        }
        print(name, switches[name]["fitness"], flush=True)
    # in plain: which numpy loops are libm underneath (value-by-value equality)
    same_as_libm = {k: int(v.sum()) for k, v in plain_prims.items() if "mask" in k}
    # pinning through the package's own worker pool, switches set late in os.environ
    pool = {}
    for label, env, ref in (("hwcaps off", PINNED, "GLIBC_TUNABLES hwcaps=-AVX2,-FMA"),
                            ("all three off", ALL_PINNED, "all three off")):
        npz = str(tmp / f"pool-{label}.npz")
        res = run_child("pool", {}, args, npz, ("--env", json.dumps(env)))
        ref_res, ref_npz = runs[ref]
        prims_vs_ref = compare_prims(npz, dict(np.load(ref_npz)))
        pool[label] = {
            "env set in os.environ before worker_pool()": env,
            "worker process": res["info"],
            "worker fits equal the subprocess-with-env run": res["fits"] == ref_res["fits"],
            "worker fits equal plain": res["fits"] == plain_fits,
            "worker primitives differing from the subprocess-with-env run":
                {k: v for k, v in prims_vs_ref.items() if v[0]},
            "parent's own libm changed by the late os.environ":
                res["this process's libm sin changed by setting os.environ late"],
        }
        print("pool", label, pool[label]["worker fits equal the subprocess-with-env run"],
              flush=True)
    # attribution: the CPG's motor speeds computed under one switch, the engine stepped
    # under another (flat ground, no feedback, speed drive: the CPG is open loop)
    rate_files = {}
    for name in ("plain", "GLIBC_TUNABLES hwcaps=-AVX2,-FMA", "OPENBLAS_CORETYPE=Prescott",
                 "NPY_DISABLE_CPU_FEATURES=X86_V3"):
        rate_files[name] = str(tmp / f"rates-{len(rate_files)}.npz")
        run_child("rates", SWITCHES[name], args, rate_files[name])
    rates_plain = dict(np.load(rate_files["plain"]))
    rate_diff = {}
    for name, f in rate_files.items():
        got = np.load(f)
        rate_diff[name] = {k: int((got[k] != v).sum()) for k, v in rates_plain.items()}
    attribution = {}
    base_run = run_child("drive", {}, args, more=("--rates", rate_files["plain"]))
    for label, cpg_switch, engine_switch in (
            ("CPG under hwcaps off, engine plain", "GLIBC_TUNABLES hwcaps=-AVX2,-FMA", "plain"),
            ("CPG plain, engine under hwcaps off", "plain", "GLIBC_TUNABLES hwcaps=-AVX2,-FMA"),
            ("CPG under Prescott, engine plain", "OPENBLAS_CORETYPE=Prescott", "plain"),
            ("CPG plain, engine under Prescott", "plain", "OPENBLAS_CORETYPE=Prescott"),
            ("CPG under NPY X86_V3 off, engine plain", "NPY_DISABLE_CPU_FEATURES=X86_V3",
             "plain"),
            ("CPG plain, engine under NPY X86_V3 off", "plain",
             "NPY_DISABLE_CPU_FEATURES=X86_V3")):
        got = run_child("drive", SWITCHES[engine_switch], args,
                        more=("--rates", rate_files[cpg_switch]))
        attribution[label] = compare_fits(got, base_run)
        print("attribution", label, attribution[label], flush=True)
    # cost of pinning: 50 evaluations (4 segments, 20 s), interleaved, median of repeats
    variants = {"plain": {}, "hwcaps off": PINNED, "all three off": ALL_PINNED}
    times: dict[str, dict[str, list[float]]] = {v: {} for v in variants}
    for _ in range(args.timing_repeats):
        for v, env in variants.items():
            t = run_child("timing", env, args, more=("--count", str(args.count)))
            for e, seconds in t.items():
                times[v].setdefault(e, []).append(seconds)
    timing_out = {v: {e: {"median_s": statistics.median(ts), "runs_s": ts}
                      for e, ts in d.items()} for v, d in times.items()}
    print("timing", json.dumps(timing_out), flush=True)
    from numpy._core._multiarray_umath import __cpu_baseline__, __cpu_dispatch__

    summary = {
        "what": "docs/measure/dispatch_switches.py: fitness bits of a genome sample under "
                "each environment switch, compared with the plain run; primitives alone",
        "machine": {"cpu": _cpu_name(), "python": platform.python_version(),
                    "numpy": np.__version__, "numpy_baseline": list(__cpu_baseline__),
                    "numpy_dispatch": list(__cpu_dispatch__), "glibc": platform.libc_ver()[1]},
        "sample": {"reference": f"{args.per_set} per segment set of {REFERENCE.name} "
                                f"(2-5 segments), both engines, {args.seconds:g} s window",
                   "bests": list(BESTS), "bests_config": "their own stored config"},
        "plain_fitness_hex": plain_fits,
        "numpy_equal_to_libm_in_plain (of 20000)": same_as_libm,
        "switches": switches,
        "cpg_rates_differing_from_plain": rate_diff,
        "attribution_head_displacement": attribution,
        "worker_pool_pinning": pool,
        "timing_50_evals": timing_out,
    }
    Path(args.out).write_text(json.dumps(summary, indent=1) + "\n")
    print("wrote", args.out)


def _cpu_name() -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--per-set", type=int, default=5)
    ap.add_argument("--count", type=int, default=50)
    ap.add_argument("--timing-repeats", type=int, default=5)
    ap.add_argument("--out", default=str(HERE / "results" / "dispatch_switches.json"))
    ap.add_argument("--child", choices=("primitives", "timing", "pool", "rates", "drive"))
    ap.add_argument("--rates", default="")
    ap.add_argument("--npz", default="")
    ap.add_argument("--env", default="{}")
    args = ap.parse_args()
    if args.child:
        child(args)
    else:
        parent(args)


if __name__ == "__main__":
    main()
