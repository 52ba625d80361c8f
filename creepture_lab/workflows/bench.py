"""``creepture-lab bench``: evaluations per second on 1 and N workers, against the physics floor.

The floor is what the physics engine alone costs: the same creatures, the same number of
bare world steps (pymunk's ``cpSpaceStep``, Box2D's ``b2World::Step``), motor speeds held
constant, no CPG and no Python around it. Each figure
is the median of ``repeats`` timed samples, each ``passes`` evaluations of the population
(long enough that scheduler jitter averages out), interleaved in one process run so that
the machine's noise hits all of them alike. ``floor_speedup`` runs the floor itself on N
processes at once: the ceiling this machine puts on any parallel speedup of the physics.

``breakdown_ms`` splits one worker's evaluation into the phases of the tick loop
(``simulation.PhaseTimer``: building the worlds, pymunk's settle passes, the CPG, motor
writes, the engine's steps, pose and contact reads, blow-up checks and fitness) plus
``transfer`` (pickling a chunk's genomes and results both ways, what a worker adds), beside
the floor; ``worker_busy`` is the share of the N-worker wall time the workers computed.
"""

from __future__ import annotations

import pickle
import statistics
import time
from concurrent.futures import ProcessPoolExecutor, wait
from typing import Any, TextIO

import numpy as np

from ..model import physics
from ..model.config import LabConfig
from ..model.genome import Genome
from ..model.simulation import PhaseTimer, simulate
from ..runs.evaluation import (
    CLOSED_POLL,
    Evaluator,
    LocalEvaluator,
    ProcessEvaluator,
    chunk_slices,
    make_evaluator,
    pack,
    worker_pool,
)
from ..runs.lifecycle import check_stop

PASSES = 3


def _floor_seconds(config: LabConfig, count: int) -> float:
    return physics.floor_seconds(config, count, config.fitness_ticks + 1)


def _floor_parallel(config: LabConfig, count: int, pool: ProcessPoolExecutor, workers: int
                    ) -> float:
    """Wall time of the floor with the same creatures split over ``workers`` processes: the
    machine's own ceiling for parallel physics (shared caches, memory, clock)."""
    share = [count // workers + (k < count % workers) for k in range(workers)]
    start = time.perf_counter()
    futures = [pool.submit(_floor_seconds, config, n) for n in share]
    while not all(f.done() for f in futures):  # a stop's safe point while they run
        check_stop()
        wait(futures, timeout=CLOSED_POLL)
    for f in futures:
        f.result()
    return time.perf_counter() - start


def run_bench(segments: int = 4, population: int = 100, workers: int = 2, repeats: int = 5,
              seconds: float = 20.0, log: TextIO | None = None,
              scheduler: str | None = None, engine: str = "pymunk",
              numerics: str = "portable") -> dict[str, Any]:
    """Evaluations per second of ``population`` random genomes on 1 and ``workers``
    processes (and a Dask ``scheduler``), against the engine's physics floor; medians of
    ``repeats`` samples. The keys are those ``creepture-lab bench --json`` prints."""
    config = LabConfig().with_overrides({"body.engine": engine, "body.segments": segments,
                                         "ga.population": max(population, 2),
                                         "ga.elites": 1, "fitness.seconds": seconds,
                                         "world.numerics": numerics})
    rng = np.random.default_rng(12345)
    genomes = [Genome.random(segments, rng) for _ in range(population)]

    def say(msg: str) -> None:
        if log:
            print(msg, file=log, flush=True)

    times: dict[str, list[float]] = {"one": [], "many": [], "floor": [], "floor_n": [],
                                     "dask": []}
    busy: list[float] = []
    phases: list[dict[str, float]] = []
    evaluators: list[tuple[str, Evaluator]] = []
    with LocalEvaluator() as one, ProcessEvaluator(workers) as many, \
            worker_pool(workers) as floor_pool, \
            (make_evaluator(workers, scheduler) if scheduler else LocalEvaluator()) as dask:
        evaluators = [("one", one), ("many", many)] + ([("dask", dask)] if scheduler else [])
        many.evaluate(genomes[: 2 * workers], config)  # start and warm the pools
        if scheduler:
            dask.evaluate(genomes[: 2 * workers], config)
        list(floor_pool.map(_floor_seconds, [config] * workers, [1] * workers))
        reference = one.evaluate(genomes, config)
        for r in range(repeats):
            for name, evaluator in evaluators:
                start = time.perf_counter()
                for _ in range(PASSES):
                    check_stop()
                    results = evaluator.evaluate(genomes, config)
                wall = time.perf_counter() - start
                times[name].append(wall / PASSES)
                if evaluator is many:  # the last pass: how much of it the workers computed
                    busy.append(sum(many.busy.values()) / (workers * wall / PASSES))
                if [x.fitness for x in results] != [x.fitness for x in reference]:
                    raise AssertionError(f"{name}: results differ between repeats")
            phases.append(_breakdown(genomes, config))
            times["floor"].append(sum(_floor_seconds(config, population)
                                      for _ in range(PASSES)) / PASSES)
            times["floor_n"].append(sum(_floor_parallel(config, population, floor_pool, workers)
                                        for _ in range(PASSES)) / PASSES)
            say(f"repeat {r + 1}/{repeats}: 1 worker {times['one'][-1]:.2f} s, "
                f"{workers} workers {times['many'][-1]:.2f} s, floor {times['floor'][-1]:.2f} s"
                f" (on {workers} processes {times['floor_n'][-1]:.2f} s) for {population} "
                "evaluations")
    return {**_summary(times, busy, phases, engine=engine, segments=segments,
                       population=population, seconds=seconds, repeats=repeats,
                       workers=workers, scheduler=scheduler), "numerics": numerics}


def _summary(times: dict[str, list[float]], busy: list[float],
             phases: list[dict[str, float]], *, engine: str, segments: int, population: int,
             seconds: float, repeats: int, workers: int, scheduler: str | None
             ) -> dict[str, Any]:
    """The medians of the samples, as ``bench --json`` prints them."""
    one_s, many_s, floor_s, floor_n_s = (statistics.median(times[k])
                                         for k in ("one", "many", "floor", "floor_n"))
    e1, en, ef = population / one_s, population / many_s, population / floor_s
    breakdown = {k: statistics.median(p[k] for p in phases) for k in phases[0]}
    return {"breakdown_ms": breakdown, "floor_ms": 1000 * floor_s / population,
            "worker_busy": statistics.median(busy),
            "evals_per_s_1": e1, "evals_per_s_n": en, "workers": workers,
            "floor_evals_per_s": ef, "overhead_ratio": ef / e1, "speedup": en / e1,
            "floor_evals_per_s_n": population / floor_n_s, "floor_speedup": floor_s / floor_n_s,
            **({"scheduler": scheduler, "evals_per_s_dask": population / statistics.median(
                times["dask"])} if scheduler else {}),
            "engine": engine, "segments": segments, "population": population, "seconds": seconds,
            "repeats": repeats, "passes": PASSES, "ms_per_eval_1": 1000 * one_s / population}


def _breakdown(genomes: list[Genome], config: LabConfig) -> dict[str, float]:
    """ms per evaluation in each phase of one worker's evaluation (as ``LocalEvaluator``
    chunks it), and in pickling its chunks both ways."""
    timer = PhaseTimer()
    transfer = 0.0
    for part in chunk_slices(len(genomes), 1):
        check_stop()
        start = time.perf_counter()
        pickle.loads(pickle.dumps(pack(genomes[part])))
        transfer += time.perf_counter() - start
        results = simulate(genomes[part], config, timer=timer, check=check_stop)
        start = time.perf_counter()
        pickle.loads(pickle.dumps(results))
        transfer += time.perf_counter() - start
    ms = {k: 1000 * v / len(genomes) for k, v in timer.seconds.items()}
    ms["transfer"] = 1000 * transfer / len(genomes)
    return ms
