"""The ``creepture-lab`` command. Every error a user can cause prints one line
``error: ...`` on stderr and exits 2. SIGINT (Ctrl-C), SIGTERM and SIGHUP stop it within a
few seconds, leaving the run directory at its last complete generation and no process
behind; it prints how to go on and exits 128 + the signal's number (130 for Ctrl-C)."""

from __future__ import annotations

import argparse
import json
import logging
import math
import os
import signal
import sys
from collections.abc import Callable, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any, NoReturn

from .. import (
    ADAPT_DEFAULTS,
    DESCRIPTORS,
    ENGINES,
    MAX_POPULATION,
    MAX_SEGMENTS,
    PRESETS,
    TERRAINS,
    ConfigError,
    CreeptureError,
    LabConfig,
    Repertoire,
    SavedGenome,
    Stopped,
    __version__,
    check_engine,
    load_config,
    load_genome,
    read_changes,
    resolve_measure,
    stop_on_signals,
    stretch_file,
)

CONFIG_HELP = f"a preset ({', '.join(PRESETS)}; default paper) or a config YAML file"

MAX_WORKERS = 512


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        sys.stderr.write(f"error: {message} (see {self.prog} --help)\n")
        raise SystemExit(2)


def _bounded(name: str, lo: int, hi: int) -> Callable[[str], int]:
    """An argparse type: an integer in [lo, hi], refused before anything is allocated."""
    def parse(text: str) -> int:
        try:
            n = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer; got {text!r}") \
                from None
        if not lo <= n <= hi:
            raise argparse.ArgumentTypeError(f"{name} must be in [{lo}, {hi}]; got {n}")
        return n
    return parse


_workers = _bounded("--workers", 1, MAX_WORKERS)


def _fraction(name: str) -> Callable[[str], float]:
    """An argparse type: a number in (0, 1]."""
    def parse(text: str) -> float:
        try:
            x = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number; got {text!r}") \
                from None
        if not (math.isfinite(x) and 0 < x <= 1):
            raise argparse.ArgumentTypeError(f"{name} must be in (0, 1]; got {text!r}")
        return x
    return parse


def _seconds(text: str) -> float:
    try:
        t = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"a time must be a number of seconds; got {text!r}") \
            from None
    if not (math.isfinite(t) and 0 < t <= 3600):
        raise argparse.ArgumentTypeError(f"a time must be in (0, 3600] s; got {text!r}")
    return t


def config_from(name_or_path: str | None, overrides: dict[str, Any] | None = None
                ) -> LabConfig:
    """A preset or config file (or the defaults) with command-line overrides, validated
    together; the engine it names must be installed."""
    config = load_config(name_or_path)
    given = {k: v for k, v in (overrides or {}).items() if v is not None}
    config = config.with_overrides(given) if given else config
    check_engine(config.body)
    resolve_measure(config)  # a measure no process could find: say so before starting
    return config


# evolve's map-elites settings
_QD_FLAGS = ("descriptors", "cells", "batch", "initial", "emitter", "tournament")


def _search_overrides(args: argparse.Namespace) -> dict[str, Any]:
    """``search.*`` overrides from evolve's --algorithm and map-elites flags."""
    out: dict[str, Any] = {"search.algorithm": args.algorithm, "search.batch": args.batch,
                           "search.initial": args.initial, "search.emitter": args.emitter,
                           "search.tournament": args.tournament}
    if args.descriptors is not None:
        names = args.descriptors.split(",")
        if len(names) != 2:
            raise ConfigError(f"--descriptors must be two names X,Y (of: "
                              f"{', '.join(d.name for d in DESCRIPTORS)}); got "
                              f"{args.descriptors!r}")
        out |= {"search.descriptor_x": names[0], "search.descriptor_y": names[1]}
    if args.cells is not None:
        try:
            cells = [int(c) for c in args.cells.split(",")]
        except ValueError:
            cells = []
        if len(cells) not in (1, 2):
            raise ConfigError(f"--cells must be N (N x N) or NX,NY; got {args.cells!r}")
        out |= {"search.cells_x": cells[0], "search.cells_y": cells[-1]}
    return out


def _evolve(args: argparse.Namespace) -> int:
    from .. import Evolution, ProgressBar, make_evaluator

    qd_flags = [f"--{f}" for f in _QD_FLAGS if getattr(args, f) is not None]
    if args.resume:
        if args.config or args.segments or args.population or args.elites or \
                args.seed is not None or args.engine or args.algorithm or qd_flags:
            raise ConfigError("--resume continues a run with its own config: give only --resume "
                              "DIR (and optionally --generations, --workers)")
    elif not args.out:
        raise ConfigError("evolve needs --out DIR (or --resume DIR)")
    overrides = {"body.segments": args.segments, "ga.population": args.population,
                 "ga.elites": args.elites, "ga.generations": args.generations,
                 "ga.seed": args.seed, "body.engine": args.engine, **_search_overrides(args)}
    config = None if args.resume else config_from(args.config, overrides)
    if config is not None and qd_flags and config.search.algorithm != "map-elites":
        raise ConfigError(f"{', '.join(qd_flags)}: map-elites settings; add --algorithm "
                          "map-elites (or search.algorithm: map-elites in the config)")
    out = Path(args.resume or args.out)
    _RESUME_HINT[:] = [f"continue with: creepture-lab evolve --resume {out}"]
    with make_evaluator(args.workers, getattr(args, "scheduler", None)) as evaluator:
        if args.resume:
            run = Evolution.resume(args.resume, evaluator)
            if args.generations is not None:
                run.set_config(run.config.with_value("ga.generations", args.generations), "cli")
        else:
            assert config is not None
            run = Evolution(config, evaluator, args.out)
        with run:
            bar = ProgressBar(run.config.ga.generations)
            print(f"evolving {_describe_search(run.config)}, {run.config.ga.generations} "
                  f"generations on {evaluator.describe()} -> {run.out}", file=sys.stderr)
            while not run.finished:
                _RESUME_HINT[:] = [f"{out} holds generation {run.generation}; continue with: "
                                   f"creepture-lab evolve --resume {out}"]
                bar.begin(run.generation + 1)
                before = run.evaluations
                stats = run.step(bar.update)
                bar.end(stats, run.evaluations - before)
    best = run.best
    if best is not None:
        print(f"best fitness {best.fitness!r} (distance {best.extra.distance:.3f}) in "
              f"generation {best.generation}; saved {out / 'best.yaml'}")
    if run.config.search.algorithm == "map-elites" and run.history:
        last = run.history[-1]
        print(f"archive: {last.coverage:.1%} of the cells filled, QD score {last.qd_score:.6g}; "
              f"saved {out / 'archive.npz'} (replay a cell: creepture-lab replay {out} "
              "--cell I,J)")
    return 0


def _describe_search(config: LabConfig) -> str:
    s = config.search
    if s.algorithm == "map-elites":
        return (f"{config.body.segments} segments by map-elites over {s.descriptor_x} x "
                f"{s.descriptor_y} ({s.cells_x} x {s.cells_y} cells), {s.initial} random "
                f"genomes then {s.batch} a generation ({s.emitter}, tournament "
                f"{s.tournament})")
    return f"{config.body.segments} segments, population {config.ga.population}"


def _experiment(args: argparse.Namespace) -> int:
    from .. import make_evaluator, run_experiment

    config = config_from(args.config, {"ga.population": args.population,
                                       "ga.elites": args.elites,
                                       "ga.generations": args.generations,
                                       "body.engine": args.engine})
    for s in args.segments:
        config.with_value("body.segments", s)  # validate every segment count up front
    _RESUME_HINT[:] = [f"run the same command again to resume {args.out} (finished runs are "
                       "kept; the run in progress continues from its last generation)"]
    with make_evaluator(args.workers, args.scheduler) as evaluator:
        run_experiment(config, args.segments, args.runs, args.seed, evaluator, args.out,
                       times=args.seconds or ())
    print((Path(args.out) / "table3.md").read_text(), end="")
    return 0


def _cell(text: str) -> tuple[int, int]:
    """An argparse type: a map-elites cell I,J."""
    try:
        i, j = (int(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--cell must be I,J (two integers); got {text!r}") \
            from None
    return i, j


def _replay(args: argparse.Namespace) -> int:
    from .. import simulate

    path = Path(args.genome)
    if (args.cell is not None or args.stretch is not None) and not path.is_dir():
        what = "--cell needs a map-elites" if args.cell is not None else "--stretch needs a"
        raise ConfigError(f"{what} run directory; {path} is not a directory")
    if args.cell is not None:
        saved = Repertoire.load(path).saved(args.cell)
    elif args.stretch is not None:
        saved = _stretch_best(path, args.stretch)
    else:
        saved = load_genome(path / "best.yaml" if path.is_dir() else path)
    changes = read_changes(path) if path.is_dir() else []
    config = saved.config
    if saved.legacy and not args.config:
        print(f"note: {args.genome} was written by creepture-lab 0.1 for its earlier body "
              "model; replaying it under the paper preset (choose another with --config)",
              file=sys.stderr)
    if args.config:  # what would this genome do under another preset or config?
        config = config_from(args.config).with_value("body.segments", saved.genome.segments)
    if args.engine:
        config = config.with_value("body.engine", args.engine)
    if args.terrain:
        config = config.with_value("world.terrain", args.terrain)
    if args.damage is not None:
        config = config.with_value("body.damage", args.damage)
    check_engine(config.body)
    times = sorted(set(args.seconds))
    result = simulate([saved.genome], config, times)[0]
    label = {t: f"{t:g}" for t in times}
    stored = saved.result.get("fitness")
    if args.json:
        def finite(x: float) -> float | None:
            return x if math.isfinite(x) else None
        print(json.dumps({"fitness": finite(result.fitness),
                          "distance": {label[t]: finite(result.distances[t]) for t in times},
                          "valid": result.valid,
                          **({"changes": [asdict(c) for c in changes]} if changes else {}),
                          **({"descriptors": {k: finite(v) for k, v in
                                              result.descriptors.items()}}
                             if result.descriptors else {})}))
        return 0
    for t in times:
        print(f"distance at {label[t]} s: {result.distances[t]!r}")
    window = f"{config.fitness.seconds:g} s window"
    print(f"fitness ({window}): {result.fitness!r}")
    if result.descriptors:
        print("descriptors: " + ", ".join(f"{k} {v:.4g}" for k, v in
                                          result.descriptors.items()))
    if not result.valid:
        print(f"invalid: {result.reason}")
    if stored is not None and config == saved.config:
        same = "identical" if stored == result.fitness else \
            f"DIFFERS by {result.fitness - stored!r}"
        print(f"stored fitness: {stored!r} ({same})")
    elif stored is not None:
        print(f"stored fitness: {stored!r} (under the genome's own config)")
    if changes:
        stretch = saved.result.get("stretch")
        print(f"settings changed {len(changes)} times in {path}" +
              (f" (this genome is the best of stretch {stretch:g})" if stretch else "") + ":")
        for c in changes:
            print(f"  {c.describe()}, stretch {c.stretch}")
    return 0


def _stretch_best(run: Path, stretch: int) -> SavedGenome:
    """The best of one stretch of a run's settings (bests/stretch-N.yaml)."""
    path = run / stretch_file(stretch)
    if not path.is_file():
        known = sorted({1, *(c.stretch for c in read_changes(run))})
        raise ConfigError(f"{run} has no best of stretch {stretch} (its stretches: "
                          f"{', '.join(map(str, known))}; a run whose settings never changed "
                          "has only best.yaml)")
    return load_genome(path)


def _bench(args: argparse.Namespace) -> int:
    from .. import run_bench

    check_engine(LabConfig().with_value("body.engine", args.engine).body)
    _RESUME_HINT[:] = ["bench keeps no state: nothing to resume"]
    report = run_bench(segments=args.segments, population=args.population,
                       workers=args.workers or os.cpu_count() or 1, repeats=args.repeats,
                       seconds=args.seconds, log=None if args.json else sys.stderr,
                       scheduler=args.scheduler, engine=args.engine)
    if args.json:
        print(json.dumps(report))
    else:
        print(f"{report['engine']}: {report['evals_per_s_1']:.1f} evals/s on 1 worker "
              f"({report['ms_per_eval_1']:.2f} ms each), "
              f"{report['evals_per_s_n']:.1f} on {report['workers']} "
              f"(speedup {report['speedup']:.2f}); physics floor "
              f"{report['floor_evals_per_s']:.1f} evals/s "
              f"(overhead ratio {report['overhead_ratio']:.3f})"
              + (f"; Dask {report['evals_per_s_dask']:.1f} evals/s" if args.scheduler else ""))
        print(f"floor speedup on {report['workers']} processes {report['floor_speedup']:.2f}; "
              f"workers busy {100 * report['worker_busy']:.0f} % of the wall time")
        print("ms per evaluation, one worker:")
        parts = report["breakdown_ms"]
        width = max(map(len, parts)) + 2
        for name, ms in parts.items():
            print(f"  {name:<{width}}{ms:8.3f}")
        print(f"  {'sum':<{width}}{sum(parts.values()):8.3f}   "
              f"(the evaluation: {report['ms_per_eval_1']:.3f}; the floor: "
              f"{report['floor_ms']:.3f})")
    return 0


def _render(args: argparse.Namespace) -> int:
    from .. import render

    path = Path(args.genome)
    saved = load_genome(path / "best.yaml" if path.is_dir() else path)
    if saved.legacy:
        print(f"note: {args.genome} was written by creepture-lab 0.1 for its earlier body "
              "model; rendering it under the paper preset", file=sys.stderr)
    config = saved.config
    if args.engine:
        config = config.with_value("body.engine", args.engine)
    _RESUME_HINT[:] = ["render keeps no state: nothing to resume"]
    out = render(saved.genome, config, args.out, seconds=args.seconds, fps=args.fps,
                 speed=args.speed, width=args.width, height=args.height)
    print(f"wrote {out} ({out.stat().st_size / 1024:.0f} KB)")
    return 0


def _adapt(args: argparse.Namespace) -> int:
    from .. import make_evaluator, recover

    rep = Repertoire.load(args.run)
    check_engine(rep.config.body)
    _RESUME_HINT[:] = ["adapt keeps no state: run it again"]
    how = "every elite" if args.every_elite else \
        f"map-guided, at most {args.max_trials} trials"
    if not args.json:
        print(f"{len(rep)} gaits in {args.run}; searching for the body with {args.damage} "
              f"({how})", flush=True)

    def said(trial: Any, ev: Any) -> None:
        i, j = rep.cells[trial.cell]
        guess = "" if math.isnan(trial.predicted) else f" (predicted {trial.predicted:.2f})"
        print(f"trial: cell {i},{j}: fitness {trial.fitness:.2f}, distance "
              f"{ev.distance:.2f}{guess}", flush=True)

    with make_evaluator(args.workers, args.scheduler) as evaluator:
        found = recover(rep, args.damage, evaluator, every_elite=args.every_elite,
                        max_trials=args.max_trials, alpha=args.alpha,
                        length_scale=args.length_scale,
                        on_trial=None if args.json or args.every_elite else said)
    best = found.search.best
    i, j = (int(v) for v in rep.cells[best.cell])
    if args.json:
        print(json.dumps({"damage": found.damage, "trials": found.search.count,
                          "cell": [i, j], "fitness": best.fitness,
                          "distance": found.best.distance, "stopped": found.search.reason}))
    else:
        print(f"found cell {i},{j} after {found.search.count} trials ({found.search.reason}): "
              f"fitness {best.fitness:.2f}, distance {found.best.distance:.2f} on the damaged "
              f"body (undamaged, this cell made {rep.fitness[best.cell]:.2f})")
    if args.save:
        saved = SavedGenome(rep.genome((i, j)), found.config,
                            {"fitness": best.fitness, "distance": found.best.distance,
                             "energy": found.best.energy, "cell": [i, j]})
        try:
            Path(args.save).write_text(saved.to_yaml())
        except OSError as exc:
            raise CreeptureError(f"cannot write {args.save}: {exc.strerror}") from None
        if not args.json:
            print(f"saved {args.save} (replay it: creepture-lab replay {args.save})")
    return 0


def _serve(args: argparse.Namespace) -> int:
    from ..lab import access
    from ..lab.server import serve

    token = args.token
    if token is not None:
        access.check_token(token, "--token")
    elif os.environ.get(access.ENV):  # set but empty counts as unset
        token = access.check_token(os.environ[access.ENV], access.ENV)
    config = config_from(args.config, {"body.engine": args.engine})
    asked = args.config is not None or args.engine is not None
    if args.resume is not None and not (Path(args.resume) / "checkpoint.npz").is_file():
        raise ConfigError(f"--resume {args.resume}: not a run directory with a generation "
                          "(no checkpoint.npz)")
    where = args.resume or args.out
    _RESUME_HINT[:] = [f"start the lab again with --resume {where} to continue"
                       if args.resume else f"start the lab again with --out {args.out} to "
                       "continue its newest run"]
    return serve(config, host=args.host, port=args.port, out=args.out, workers=args.workers,
                 scheduler=args.scheduler, start=args.start, fps=args.fps, token=token,
                 on_stop=lambda hint: _RESUME_HINT.__setitem__(slice(None), [hint]),
                 resume=args.resume, adopt=not asked,
                 changes=config if args.resume is not None and asked else None)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="creepture-lab", description="Evolve CPG-driven Creeptures (2014 paper) "
                "headless, or in the browser lab.")
    p.add_argument("--version", action="version", version=f"creepture-lab {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    e = sub.add_parser("evolve", help="run the GA (or MAP-Elites) headless into a run "
                       "directory")
    e.add_argument("--config", help=CONFIG_HELP)
    e.add_argument("--engine", choices=ENGINES, help="physics engine (default: the config's)")
    e.add_argument("--segments", type=int)
    e.add_argument("--population", type=int)
    e.add_argument("--elites", type=int)
    e.add_argument("--generations", type=int)
    e.add_argument("--seed", type=int)
    e.add_argument("--workers", type=_workers, help="worker processes (default: CPU count)")
    e.add_argument("--scheduler", metavar="ADDRESS", help="evaluate on a Dask cluster: "
                   "tcp://HOST:PORT, or 'local' for a LocalCluster (needs the [cluster] extra)")
    e.add_argument("--algorithm", choices=("ga", "map-elites"), help="the search (default: "
                   "the config's): ga, or map-elites, a map of gaits (needs the [qd] extra)")
    e.add_argument("--descriptors", metavar="X,Y", help="map-elites: the grid's two behaviour "
                   f"descriptors, of {', '.join(d.name for d in DESCRIPTORS)}")
    e.add_argument("--cells", metavar="N|NX,NY", help="map-elites: cells per axis")
    e.add_argument("--batch", type=int, help="map-elites: genomes a generation after the first")
    e.add_argument("--initial", type=int, help="map-elites: random genomes in the first "
                   "generation")
    e.add_argument("--emitter", metavar="KIND", help="map-elites: how a child is made, "
                   "mutation (a mutant of one elite) or crossover (two elites crossed, then "
                   "mutated)")
    e.add_argument("--tournament", type=int, metavar="K", help="map-elites: each parent is "
                   "the fittest of K elites drawn uniformly (1: uniform choice)")
    e.add_argument("--out", help="run directory to write")
    e.add_argument("--resume", metavar="DIR", help="continue the run in DIR")
    e.set_defaults(func=_evolve)

    x = sub.add_parser("experiment", help="the paper's Table 3: several runs per segment count")
    x.add_argument("--config", help=CONFIG_HELP)
    x.add_argument("--engine", choices=ENGINES, help="physics engine (default: the config's)")
    x.add_argument("--segments", type=_bounded("--segments", 1, MAX_SEGMENTS), nargs="+",
                   default=[2, 3, 4, 5])
    x.add_argument("--runs", type=_bounded("--runs", 1, 1000), default=3)
    x.add_argument("--generations", type=int, default=150)
    x.add_argument("--population", type=int, default=100)
    x.add_argument("--elites", type=int)
    x.add_argument("--seed", type=_bounded("--seed", 0, 2**63 - 1), default=0)
    x.add_argument("--workers", type=_workers)
    x.add_argument("--scheduler", metavar="ADDRESS", help="evaluate on a Dask cluster")
    x.add_argument("--seconds", type=_seconds, nargs="+", metavar="T",
                   help="also replay each best to these times (beside 20, 40, 60 s)")
    x.add_argument("--out", required=True, help="experiment directory (resumable)")
    x.set_defaults(func=_experiment)

    r = sub.add_parser("replay", help="re-simulate a saved genome (under its own config, or "
                       "another)")
    r.add_argument("genome", help="genome YAML (e.g. a run's best.yaml), or a run directory "
                   "(its best.yaml, or with --cell a cell of its archive)")
    r.add_argument("--cell", type=_cell, metavar="I,J", help="replay the elite of this cell "
                   "of a map-elites run's archive")
    r.add_argument("--stretch", type=_bounded("--stretch", 1, 1_000_000), metavar="N",
                   help="replay the best of stretch N of a run's settings (each change of "
                   "settings starts the next; a run directory's changes are listed after "
                   "the replay)")
    r.add_argument("--config", help=f"evaluate under this instead: {CONFIG_HELP}")
    r.add_argument("--engine", choices=ENGINES, help="evaluate on this physics engine")
    r.add_argument("--terrain", choices=TERRAINS, help="evaluate on this terrain (its other "
                   "parameters from the config)")
    r.add_argument("--damage", metavar="SPEC", help="evaluate on a damaged body: dead:J, "
                   "stuck:J[@DEG], lost:S, comma-separated, from 1 ('' for none)")
    r.add_argument("--seconds", type=_seconds, nargs="+", default=[20.0, 40.0, 60.0])
    r.add_argument("--json", action="store_true", help="print one JSON object")
    r.set_defaults(func=_replay)

    a = sub.add_parser("adapt", help="find a gait for a damaged body in a map-elites run's "
                       "repertoire (map-guided trial and error)")
    a.add_argument("run", help="a map-elites run directory (its archive.npz)")
    a.add_argument("--damage", required=True, metavar="SPEC",
                   help="the damage: dead:J, stuck:J[@DEG], lost:S, comma-separated, from 1")
    a.add_argument("--max-trials", type=_bounded("--max-trials", 1, 10_000), default=20)
    a.add_argument("--alpha", type=_fraction("--alpha"), default=ADAPT_DEFAULTS.alpha,
                   help="stop once a trial reaches this fraction of the best prediction "
                   f"(default {ADAPT_DEFAULTS.alpha:g}, piloted; the paper's "
                   f"{ADAPT_DEFAULTS.paper_alpha:g})")
    a.add_argument("--length-scale", type=_fraction("--length-scale"),
                   help="the GP kernel's length scale, on descriptors in [0, 1] (default: "
                   f"{ADAPT_DEFAULTS.cells_per_length:g} cells of the grid, piloted; the paper's "
                   "0.4 on its "
                   f"grid of 5 is {ADAPT_DEFAULTS.paper_cells_per_length:g} cells)")
    a.add_argument("--every-elite", action="store_true",
                   help="the baseline instead: try every elite")
    a.add_argument("--save", metavar="FILE", help="write the gait found as a genome file")
    a.add_argument("--workers", type=_workers, help="worker processes (default: CPU count)")
    a.add_argument("--scheduler", metavar="ADDRESS", help="evaluate on a Dask cluster")
    a.add_argument("--json", action="store_true", help="print one JSON object")
    a.set_defaults(func=_adapt)

    b = sub.add_parser("bench", help="evaluations per second against the physics floor")
    b.add_argument("--segments", type=_bounded("--segments", 1, MAX_SEGMENTS), default=4)
    b.add_argument("--population", type=_bounded("--population", 2, MAX_POPULATION),
                   default=100)
    b.add_argument("--workers", type=_workers)
    b.add_argument("--repeats", type=_bounded("--repeats", 1, 100), default=5,
                   help="timed samples (medians reported)")
    b.add_argument("--seconds", type=_seconds, default=20.0, help="simulated seconds per eval")
    b.add_argument("--scheduler", metavar="ADDRESS",
                   help="also time a Dask cluster ('local': a LocalCluster) in the same run")
    b.add_argument("--engine", choices=ENGINES, default="pymunk")
    b.add_argument("--json", action="store_true")
    b.set_defaults(func=_bench)

    g = sub.add_parser("render", help="an animation of a saved genome's gait (GIF, or video "
                       "with the [video] extra)")
    g.add_argument("genome", help="genome YAML (e.g. a run's best.yaml), or a run directory")
    g.add_argument("--out", required=True, help="file to write; its suffix picks the format: "
                   ".gif, or .mp4/.webm (needs the [video] extra)")
    g.add_argument("--engine", choices=ENGINES, help="physics engine (default: the genome's "
                   "config's)")
    g.add_argument("--seconds", type=float, default=6.0, help="simulated seconds (default 6)")
    g.add_argument("--fps", type=float, default=15.0, help="frames a second (default 15)")
    g.add_argument("--speed", type=float, default=1.0,
                   help="playback speed, 2 = twice real time (default 1)")
    g.add_argument("--width", type=int, default=480, help="pixels (default 480)")
    g.add_argument("--height", type=int, default=200, help="pixels (default 200)")
    g.set_defaults(func=_render)

    s = sub.add_parser("serve", help="start the browser lab")
    s.add_argument("--host", default="127.0.0.1", help="address to listen on (default "
                   "127.0.0.1; any other requires a token, see --token)")
    s.add_argument("--token", help="require this token of every visitor; the address "
                   "printed at start carries it (?token=...). At least 16 letters, digits or "
                   "- . _ ~. Default: $CREEPTURE_LAB_TOKEN if set, else a new one on any "
                   "host but loopback (which stays open)")
    s.add_argument("--port", type=_bounded("--port", 0, 65535), default=8080)
    s.add_argument("--config", help=CONFIG_HELP)
    s.add_argument("--engine", choices=ENGINES, help="physics engine (default: the config's)")
    s.add_argument("--out", default="runs/lab", help="where the lab's runs go (default: "
                   "runs/lab); its newest run is continued if it was made under the config "
                   "asked for (any, if no --config or --engine is given)")
    s.add_argument("--resume", metavar="RUN", help="continue this run directory (what serve "
                   "prints when stopped) under its own settings; with --config, that "
                   "config's settings apply from its next generation, on its record")
    s.add_argument("--workers", type=_workers)
    s.add_argument("--scheduler", metavar="ADDRESS", help="evaluate on a Dask cluster")
    s.add_argument("--start", action="store_true", help="start evolving at once")
    s.add_argument("--fps", type=_bounded("--fps", 5, 60), default=30,
                   help="playback frame-rate cap (default 30; also on the Playback tab): "
                   "every frame is rendered by every open page")
    s.set_defaults(func=_serve)
    return p


_RESUME_HINT: list[str] = []  # how to go on after a stop, as the command knows it
STOP_WITHIN = 4.0  # s: a stop still unwinding by then is finished by force (promise: 5 s)


def _stop_line(signum: int) -> str:
    hint = _RESUME_HINT[0] if _RESUME_HINT else "nothing had started"
    return f"stopped by {signal.Signals(signum).name}; {hint}"


def main(argv: Sequence[str] | None = None) -> int:
    logging.basicConfig(level=logging.WARNING, format="warning: %(message)s")
    args = build_parser().parse_args(argv)
    _RESUME_HINT[:] = []
    try:
        with stop_on_signals(deadline=STOP_WITHIN, last_words=_stop_line):
            return int(args.func(args))
    except Stopped as stop:
        print(f"\n{_stop_line(stop.signum)}", file=sys.stderr)
        return stop.exit_code
    except CreeptureError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("\ninterrupted; the run directory holds the last complete generation",
              file=sys.stderr)
        return 130
    except OSError as exc:
        where = f" {exc.filename}" if getattr(exc, "filename", None) else ""
        print(f"error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
