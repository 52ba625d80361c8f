"""What each ``creepture-lab`` subcommand does, given its parsed arguments (``parser``).
Each says, on ``args.hint``, how to go on if a signal stops it."""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from dataclasses import asdict
from pathlib import Path
from typing import Any

from .. import (
    DESCRIPTORS,
    LAB_PRESET,
    Change,
    ConfigError,
    CreeptureError,
    Evaluation,
    Genome,
    LabConfig,
    Repertoire,
    SavedGenome,
    Spread,
    check_engine,
    jitter_spread,
    load_config,
    load_genome,
    machine_note,
    read_changes,
    resolve_measure,
    stretch_file,
)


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
_QD_FLAGS = ("descriptors", "cells", "batch", "initial", "emitter", "tournament", "emitters",
             "learning_rate", "patience", "fitness_emitters")


def _search_overrides(args: argparse.Namespace) -> dict[str, Any]:
    """``search.*`` overrides from evolve's --algorithm and map-elites flags."""
    out: dict[str, Any] = {"search.algorithm": args.algorithm, "search.batch": args.batch,
                           "genome.encoding": args.encoding,
                           "genome.wave_states": args.wave_states,
                           "genome.switch_after": args.switch_after,
                           "genome.switch_from": args.switch_from,
                           "genome.switch_patience": args.switch_patience,
                           "genome.switch_sigma": args.switch_sigma,
                           "search.sigma": args.sigma,
                           "search.restart": args.restart,
                           "search.stall_generations": args.stall_generations,
                           "search.initial": args.initial, "search.emitter": args.emitter,
                           "search.tournament": args.tournament,
                           "search.emitters": args.emitters,
                           "search.learning_rate": args.learning_rate,
                           "search.patience": args.patience,
                           "search.fitness_emitters": args.fitness_emitters}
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


def evolve(args: argparse.Namespace) -> int:
    from .. import Evolution, ProgressBar, make_evaluator

    qd_flags = [f"--{f}" for f in _QD_FLAGS if getattr(args, f) is not None]
    if args.resume:
        if args.config or args.segments or args.population or args.elites or \
                args.seed is not None or args.engine or args.algorithm or qd_flags or \
                args.encoding or args.wave_states or args.sigma is not None or args.start \
                or args.restart or args.stall_generations is not None \
                or args.switch_after is not None or args.switch_from \
                or args.switch_patience is not None or args.switch_sigma is not None:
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
    args.hint.say(f"continue with: creepture-lab evolve --resume {out}")
    with make_evaluator(args.workers, getattr(args, "scheduler", None)) as evaluator:
        if args.resume:
            run = Evolution.resume(args.resume, evaluator)
            if args.generations is not None:
                run.set_config(run.config.with_value("ga.generations", args.generations), "cli")
        else:
            assert config is not None
            run = Evolution(config, evaluator, args.out, start=_start(args.start, config,
                                                                   args.wave_states))
        with run:
            bar = ProgressBar(run.config.ga.generations)
            print(f"evolving {_describe_search(run.config)}, {run.config.ga.generations} "
                  f"generations on {evaluator.describe()} -> {run.out}", file=sys.stderr)
            while not run.finished:
                args.hint.say(f"{out} holds generation {run.generation}; continue with: "
                                   f"creepture-lab evolve --resume {out}")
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


def _start(path: str | None, config: LabConfig, rule: str | None) -> Genome | None:
    """evolve --from: the genome, grown to the run's body if it has another length (its
    states by ``rule``, --wave-states, or else by its own rule)."""
    if path is None:
        return None
    saved = _genome_file(Path(path))
    if saved.genome.segments == config.body.segments:
        return saved.genome
    return _regrow(saved, config.body.segments, rule)


def _regrow(saved: SavedGenome, segments: int, rule: str | None) -> Genome:
    """A wave genome (or a 2-segment one) on ``segments``: its genes come back by the rule
    it was made with (a 2-segment genome is its genes), then grow by ``rule`` or that one."""
    from .. import grow

    own = saved.config.genome.wave_states
    return grow(grow(saved.genome, 2, own), segments, rule or own)


def _describe_search(config: LabConfig) -> str:
    s = config.search
    if s.algorithm == "map-elites":
        emitter = f"{s.emitter}, tournament {s.tournament}"
        if s.emitter == "cma-mae":
            emitter = f"cma-mae: {s.emitters} CMA-ES, alpha {s.learning_rate:g}, " \
                f"patience {s.patience}, sigma {s.sigma:g}"
            if s.fitness_emitters:
                emitter += f", {s.fitness_emitters} ranking by fitness"
        return (f"{config.body.segments} segments by map-elites over {s.descriptor_x} x "
                f"{s.descriptor_y} ({s.cells_x} x {s.cells_y} cells), {s.initial} random "
                f"genomes then {s.batch} a generation ({emitter})")
    genes = "" if config.genome.encoding == "direct" else f", {config.genome.encoding} genes"
    if config.genome.switch_after:
        genes += f", direct after generation {config.genome.switch_after}"
        if config.genome.switch_patience:
            genes += f" or {config.genome.switch_patience} without a better wave best"
        if config.genome.switch_from == "best" and s.algorithm == "ga":
            genes += " from the best"
        if config.genome.switch_sigma:
            genes += f", then sigma {config.genome.switch_sigma:g}"
    if s.algorithm == "cma-es":
        restart = "" if s.restart == "none" else f", restart at {s.restart}"
        if s.stall_generations:  # set only with a restart (LabConfig checks)
            restart += f" after {s.stall_generations} stalled generations"
        return f"{config.body.segments} segments by cma-es (sigma {s.sigma:g}{restart}){genes}"
    return f"{config.body.segments} segments by {s.algorithm}, population " \
        f"{config.ga.population}{genes}"


def experiment(args: argparse.Namespace) -> int:
    from .. import make_evaluator, run_experiment

    config = config_from(args.config, {"ga.population": args.population,
                                       "ga.elites": args.elites,
                                       "ga.generations": args.generations,
                                       "body.engine": args.engine})
    for s in args.segments:
        config.with_value("body.segments", s)  # validate every segment count up front
    args.hint.say(f"run the same command again to resume {args.out} (finished runs are "
                       "kept; the run in progress continues from its last generation)")
    with make_evaluator(args.workers, args.scheduler) as evaluator:
        run_experiment(config, args.segments, args.runs, args.seed, evaluator, args.out,
                       times=args.seconds or ())
    print((Path(args.out) / "table3.md").read_text(), end="")
    return 0


def replay(args: argparse.Namespace) -> int:
    from .. import simulate

    path = Path(args.genome)
    saved = _genome_to_replay(path, args)
    if args.segments is not None:
        saved = _grown(saved, args.segments, args.wave_states)
    elif args.wave_states:
        raise ConfigError("--wave-states grows a genome: give --segments N with it")
    config = _replay_config(saved, args)
    check_engine(config.body)
    times = sorted(set(args.seconds))
    result = simulate([saved.genome], config, times)[0]
    note = None if saved.legacy else machine_note(saved.config.world.numerics, saved.machine)
    if note:  # after the replay, so that an error stays the one line it is
        print(f"note: {args.genome}: {note}", file=sys.stderr)
    changes = read_changes(path) if path.is_dir() else []
    spreads = jitter_spread(saved.genome, config, args.jitter, args.repeats, times) \
        if args.jitter else []
    if args.json:
        _print_json(result, times, changes, spreads)
    else:
        _print_replay(result, times, saved, config)
        if spreads:
            print(f"over {args.repeats} replays with initial states jittered by up to "
                  f"{args.jitter:g}:")
            for s in spreads:
                print(f"  {s.describe()}")
        if changes:
            stretch = saved.result.get("stretch")
            print(f"settings changed {len(changes)} times in {path}" +
                  (f" (this genome is the best of stretch {stretch:g})" if stretch else "") +
                  ":")
            for c in changes:
                print(f"  {c.describe()}, stretch {c.stretch}")
    return 0


def _genome_to_replay(path: Path, args: argparse.Namespace) -> SavedGenome:
    """A genome file, or a run directory's best, map cell (--cell) or stretch's best."""
    if (args.cell is not None or args.stretch is not None) and not path.is_dir():
        what = "--cell needs a map-elites" if args.cell is not None else "--stretch needs a"
        raise ConfigError(f"{what} run directory; {path} is not a directory")
    if args.cell is not None:
        return Repertoire.load(path).saved(args.cell)
    if args.stretch is not None:
        return _stretch_best(path, args.stretch)
    return _genome_file(path)


def _genome_file(path: Path) -> SavedGenome:
    """A genome file, or a run directory's best.yaml."""
    return load_genome(path / "best.yaml" if path.is_dir() else path)


def _grown(saved: SavedGenome, segments: int, rule: str | None = None) -> SavedGenome:
    """A wave genome (or a 2-segment one) on ``segments``, its states grown by ``rule`` (the
    genome's own by default), under its config for that body."""
    rule = rule or saved.config.genome.wave_states
    config = saved.config.with_overrides({"body.segments": segments, "body.damage": "",
                                          "genome.wave_states": rule})
    return SavedGenome(_regrow(saved, segments, rule), config, {}, saved.legacy, saved.machine)


def _replay_config(saved: SavedGenome, args: argparse.Namespace) -> LabConfig:
    """The genome's own config, or what --config, --engine, --terrain, --damage ask."""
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
    return config


def _print_json(result: Evaluation, times: list[float], changes: list[Change],
                spreads: list[Spread]) -> None:
    def finite(x: float) -> float | None:
        return x if math.isfinite(x) else None

    print(json.dumps({"fitness": finite(result.fitness),
                      "distance": {f"{t:g}": finite(result.distances[t]) for t in times},
                      "valid": result.valid,
                      **({"changes": [asdict(c) for c in changes]} if changes else {}),
                      **({"jitter": {f"{s.seconds:g}": s.to_dict() for s in spreads}}
                         if spreads else {}),
                      **({"descriptors": {k: finite(v) for k, v in
                                          result.descriptors.items()}}
                         if result.descriptors else {})}))


def _print_replay(result: Evaluation, times: list[float], saved: SavedGenome,
                  config: LabConfig) -> None:
    for t in times:
        print(f"distance at {t:g} s: {result.distances[t]!r}")
    print(f"fitness ({config.fitness.seconds:g} s window): {result.fitness!r}")
    if result.descriptors:
        print("descriptors: " + ", ".join(f"{k} {v:.4g}" for k, v in
                                          result.descriptors.items()))
    if not result.valid:
        print(f"invalid: {result.reason}")
    stored = saved.result.get("fitness")
    if stored is not None and config == saved.config:
        same = "identical" if stored == result.fitness else \
            f"DIFFERS by {result.fitness - stored!r}"
        print(f"stored fitness: {stored!r} ({same})")
    elif stored is not None:
        print(f"stored fitness: {stored!r} (under the genome's own config)")


def _stretch_best(run: Path, stretch: int) -> SavedGenome:
    """The best of one stretch of a run's settings (bests/stretch-N.yaml)."""
    path = run / stretch_file(stretch)
    if not path.is_file():
        known = sorted({1, *(c.stretch for c in read_changes(run))})
        raise ConfigError(f"{run} has no best of stretch {stretch} (its stretches: "
                          f"{', '.join(map(str, known))}; a run whose settings never changed "
                          "has only best.yaml)")
    return load_genome(path)


def pick(args: argparse.Namespace) -> int:
    from .. import RunLock, RunLockedError, make_evaluator, pick_sturdiest, save_pick

    run = Path(args.run)
    if not run.is_dir():
        raise ConfigError(f"{run} is not a run directory")
    if RunLock.held_by_other(run):
        raise RunLockedError(f"{run} is being written by a run: pick it once the run stops")
    args.hint.say("pick keeps no state: run it again")
    with make_evaluator(args.workers, args.scheduler) as evaluator:
        check_engine(load_config(run / "config.yaml").body)
        found = pick_sturdiest(run, evaluator, args.candidates, args.copies, args.seed)
    path = save_pick(found, run, args.out)
    if args.json:
        print(json.dumps({"generation": found.generation, "picked": found.picked.source,
                          "file": str(path), "copies": args.copies, "seed": args.seed,
                          "candidates": [{"source": c.source, "run_fitness": c.run_fitness,
                                          "fitness": c.evaluation.fitness,
                                          "distance": c.evaluation.distance}
                                         for c in found.candidates]}))
        return 0
    print(f"{len(found.candidates)} genomes of {run} (generation {found.generation}), each "
          f"scored by its worst over {args.copies} copies jittered by up to "
          f"{found.config.fitness.jitter:g} (seed {args.seed}):")
    for i, c in enumerate(found.candidates):
        mark = "  <- picked" if i == found.chosen else ""
        print(f"  {c.source:>9}: {c.run_fitness:8.3f} in the run, {c.evaluation.fitness:8.3f} "
              f"now{mark}")
    print(f"saved {path} (replay it: creepture-lab replay {path})")
    return 0


def bench(args: argparse.Namespace) -> int:
    from .. import run_bench

    check_engine(LabConfig().with_value("body.engine", args.engine).body)
    args.hint.say("bench keeps no state: nothing to resume")
    report = run_bench(segments=args.segments, population=args.population,
                       workers=args.workers or os.cpu_count() or 1, repeats=args.repeats,
                       seconds=args.seconds, log=None if args.json else sys.stderr,
                       scheduler=args.scheduler, engine=args.engine,
                       numerics=args.numerics)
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


def compare(args: argparse.Namespace) -> int:
    from .. import plot_groups, read_groups, table_of_groups

    args.hint.say("compare keeps no state: nothing to resume")
    groups = read_groups(args.groups)
    print("best fitness within N evaluations, median [interquartile range] over runs:")
    print(table_of_groups(groups, sorted(set(args.at))), end="")
    if args.out:
        plot_groups(groups, Path(args.out), args.title)
        print(f"saved {args.out}")
    return 0


def render(args: argparse.Namespace) -> int:
    from .. import render

    path = Path(args.genome)
    saved = _genome_file(path)
    if saved.legacy:
        print(f"note: {args.genome} was written by creepture-lab 0.1 for its earlier body "
              "model; rendering it under the paper preset", file=sys.stderr)
    config = saved.config
    if args.engine:
        config = config.with_value("body.engine", args.engine)
    args.hint.say("render keeps no state: nothing to resume")
    out = render(saved.genome, config, args.out, seconds=args.seconds, fps=args.fps,
                 speed=args.speed, width=args.width, height=args.height)
    print(f"wrote {out} ({out.stat().st_size / 1024:.0f} KB)")
    return 0


def adapt(args: argparse.Namespace) -> int:
    from .. import make_evaluator, recover

    rep = Repertoire.load(args.run)
    check_engine(rep.config.body)
    args.hint.say("adapt keeps no state: run it again")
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


def serve(args: argparse.Namespace) -> int:
    from ..lab import access
    from ..lab.server import serve

    token = args.token
    if token is not None:
        access.check_token(token, "--token")
    elif os.environ.get(access.ENV):  # set but empty counts as unset
        token = access.check_token(os.environ[access.ENV], access.ENV)
    # no config: the lab's preset (the paper's creature, evolved by HybrID)
    config = config_from(args.config or LAB_PRESET, {"body.engine": args.engine})
    asked = args.config is not None or args.engine is not None
    if args.resume is not None and not (Path(args.resume) / "checkpoint.npz").is_file():
        raise ConfigError(f"--resume {args.resume}: not a run directory with a generation "
                          "(no checkpoint.npz)")
    where = args.resume or args.out
    args.hint.say(f"start the lab again with --resume {where} to continue"
                       if args.resume else f"start the lab again with --out {args.out} to "
                       "continue its newest run")
    return serve(config, host=args.host, port=args.port, out=args.out, workers=args.workers,
                 scheduler=args.scheduler, start=args.start, fps=args.fps, token=token,
                 on_stop=args.hint.say,
                 resume=args.resume, adopt=not asked,
                 changes=config if args.resume is not None and asked else None)


