"""The ``creepture-lab`` command line's arguments: one function a subcommand, and the
argument types that check a value at parse time (a one-line error, exit 2)."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable
from typing import Any, NoReturn

from .. import (
    ADAPT_DEFAULTS,
    ALGORITHMS,
    DESCRIPTORS,
    ENCODINGS,
    ENGINES,
    MAX_POPULATION,
    MAX_SEGMENTS,
    PICK_DEFAULTS,
    PRESETS,
    RESTARTS,
    SWITCH_FROM,
    TERRAINS,
    WAVE_STATES,
    __version__,
)
from . import commands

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


def _jitter(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not 0.0 < value <= 0.1:
        raise argparse.ArgumentTypeError(f"--jitter must be a number in (0, 0.1]; got {text!r}")
    return value


def _seconds(text: str) -> float:
    try:
        t = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"a time must be a number of seconds; got {text!r}") \
            from None
    if not (math.isfinite(t) and 0 < t <= 3600):
        raise argparse.ArgumentTypeError(f"a time must be in (0, 3600] s; got {text!r}")
    return t


def _cell(text: str) -> tuple[int, int]:
    """An argparse type: a map-elites cell I,J."""
    try:
        i, j = (int(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--cell must be I,J (two integers); got {text!r}") \
            from None
    return i, j



def _add_evolve(sub: Any) -> None:
    """`evolve`'s arguments."""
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
    e.add_argument("--algorithm", choices=ALGORITHMS,
                   help="the search (default: the config's): ga; map-elites, a map of gaits "
                   "(needs the [qd] extra); random, random sampling (the baseline); or "
                   "cma-es")
    _add_genes(e)
    e.add_argument("--sigma", type=float, help="cma-es: the initial step size")
    e.add_argument("--restart", choices=RESTARTS, help="cma-es: when the distribution "
                   "stalls, none (go on), random (start again at a random genome) or best "
                   "(at the run's best)")
    e.add_argument("--stall-generations", type=int, metavar="N", help="cma-es restarts: "
                   "generations with no better genome before a distribution has stalled "
                   "(default 0: 10 + 30 genes / population)")
    e.add_argument("--from", dest="start", metavar="GENOME", help="start from this genome "
                   "(a genome file or a run directory's best; a wave or 2-segment genome is "
                   "grown to --segments): the GA's first generation holds it, CMA-ES' first "
                   "mean is it; kept as start.yaml")
    _add_map_elites(e)
    e.add_argument("--out", help="run directory to write")
    e.add_argument("--resume", metavar="DIR", help="continue the run in DIR")
    e.set_defaults(func=commands.evolve)


def _add_genes(e: Any) -> None:
    """`evolve`'s genes: the encoding and HybrID's switch to direct genes."""
    e.add_argument("--encoding", choices=ENCODINGS, help="the genes (default: the config's): "
                   "direct, every weight and state; or wave, a 2-segment genome copied along "
                   "the body")
    e.add_argument("--wave-states", choices=WAVE_STATES, help="wave: each segment's initial "
                   "states, linear (from the tail's to the head's) or alternate (the two "
                   "segments' states in turn); also how a --from genome of another length "
                   "grows (default: its own rule)")
    e.add_argument("--switch-after", type=int, metavar="N", help="wave, with the ga "
                   "or cma-es: after N generations go on with direct genes, the GA's "
                   "population expanded, CMA-ES' mean at the wave best (HybrID; default: the "
                   "config's, 0: never)")
    e.add_argument("--switch-from", choices=SWITCH_FROM, help="--switch-after: the direct "
                   "GA starts from the whole wave population (population) or from fresh "
                   "random genomes and the wave best (best; default: the config's)")
    e.add_argument("--switch-patience", type=int, metavar="G", help="--switch-after: "
                   "switch sooner, once the wave best has not improved for G generations "
                   "(default: the config's, 0: at --switch-after only)")
    e.add_argument("--switch-sigma", type=float, metavar="S", help="--switch-after with "
                   "cma-es: the direct CMA-ES' initial step around the wave best (default: "
                   "the config's, 0: --sigma)")


def _add_map_elites(e: Any) -> None:
    """`evolve`'s map-elites settings."""
    e.add_argument("--descriptors", metavar="X,Y", help="map-elites: the grid's two behaviour "
                   f"descriptors, of {', '.join(d.name for d in DESCRIPTORS)}")
    e.add_argument("--cells", metavar="N|NX,NY", help="map-elites: cells per axis")
    e.add_argument("--batch", type=int, help="map-elites: genomes a generation after the first")
    e.add_argument("--initial", type=int, help="map-elites: random genomes in the first "
                   "generation")
    e.add_argument("--emitter", metavar="KIND", help="map-elites: how children are made, "
                   "mutation (a mutant of one elite), crossover (two elites crossed, then "
                   "mutated) or cma-mae (CMA-ES instances ranking by improvement)")
    e.add_argument("--emitters", type=int, metavar="N", help="map-elites cma-mae: CMA-ES "
                   "instances sharing each generation's batch")
    e.add_argument("--patience", type=int, metavar="N", help="map-elites cma-mae: restart an "
                   "instance after N generations in a row improving no cell")
    e.add_argument("--fitness-emitters", type=int, metavar="N", help="map-elites cma-mae: N "
                   "of the instances rank by fitness (CMA-ME's optimizing emitters) and "
                   "restart only when converged")
    e.add_argument("--learning-rate", type=float, metavar="ALPHA", help="map-elites cma-mae: "
                   "how far a cell's threshold moves towards a genome that beats it (1: CMA-ME)")
    e.add_argument("--tournament", type=int, metavar="K", help="map-elites: each parent is "
                   "the fittest of K elites drawn uniformly (1: uniform choice)")


def _add_experiment(sub: Any) -> None:
    """`experiment`'s arguments."""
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
    x.set_defaults(func=commands.experiment)


def _add_replay(sub: Any) -> None:
    """`replay`'s arguments."""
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
    r.add_argument("--segments", type=_bounded("--segments", 1, MAX_SEGMENTS), metavar="N",
                   help="grow a wave genome (or any 2-segment genome) to N segments and "
                   "replay that (docs/config.md, genome.encoding)")
    r.add_argument("--wave-states", choices=WAVE_STATES, help="with --segments: grow the "
                   "initial states by this rule (default: the rule the genome was made "
                   "with; any rule grows a 2-segment genome)")
    r.add_argument("--engine", choices=ENGINES, help="evaluate on this physics engine")
    r.add_argument("--terrain", choices=TERRAINS, help="evaluate on this terrain (its other "
                   "parameters from the config)")
    r.add_argument("--damage", metavar="SPEC", help="evaluate on a damaged body: dead:J, "
                   "stuck:J[@DEG], lost:S, comma-separated, from 1 ('' for none)")
    r.add_argument("--seconds", type=_seconds, nargs="+", default=[20.0, 40.0, 60.0])
    r.add_argument("--jitter", type=_jitter, metavar="EPS",
                   help="also replay it --repeats times with its initial states moved by up "
                   "to EPS, and report the spread of the distances (docs/numerics.md)")
    r.add_argument("--repeats", type=_bounded("--repeats", 1, 1000), default=20,
                   help="jittered replays (with --jitter; default 20)")
    r.add_argument("--json", action="store_true", help="print one JSON object")
    r.set_defaults(func=commands.replay)


def _add_adapt(sub: Any) -> None:
    """`adapt`'s arguments."""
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
    a.set_defaults(func=commands.adapt)


def _add_pick(sub: Any) -> None:
    """`pick`'s arguments."""
    p = sub.add_parser("pick", help="pick, from a run's champion and last population, the "
                       "genome whose gait holds best under fresh jittered copies")
    p.add_argument("run", help="a run directory with its checkpoint (a GA, CMA-ES or HybrID "
                   "run)")
    p.add_argument("--candidates", type=_bounded("--candidates", 1, MAX_POPULATION),
                   default=PICK_DEFAULTS.candidates,
                   help="the last population's best this many, beside the champion "
                   f"(default {PICK_DEFAULTS.candidates})")
    p.add_argument("--copies", type=_bounded("--copies", 1, 100),
                   default=PICK_DEFAULTS.copies, help="jittered copies each is scored on "
                   f"(default {PICK_DEFAULTS.copies}), initial states moved by up to the run's "
                   "fitness.jitter (1e-9 unless set)")
    p.add_argument("--seed", type=_bounded("--seed", 1, 2**62), default=PICK_DEFAULTS.seed,
                   help="the copies' seed (default 1; replay --jitter's copies are another "
                   "draw)")
    p.add_argument("--out", metavar="FILE", help="write the picked genome here (default: "
                   "the run's picked.yaml)")
    p.add_argument("--workers", type=_workers, help="worker processes (default: CPU count)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="evaluate on a Dask cluster")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=commands.pick)


def _add_bench(sub: Any) -> None:
    """`bench`'s arguments."""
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
    b.add_argument("--numerics", choices=("portable", "native"), default="portable",
                   help="world.numerics of the evaluations (docs/numerics.md)")
    b.add_argument("--json", action="store_true")
    b.set_defaults(func=commands.bench)


def _add_render(sub: Any) -> None:
    """`render`'s arguments."""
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
    g.set_defaults(func=commands.render)


def _add_compare(sub: Any) -> None:
    """`compare`'s arguments."""
    c = sub.add_parser("compare", help="best fitness against evaluations for groups of runs "
                       "(median and interquartile range)")
    c.add_argument("groups", nargs="+", metavar="RUNS", help="a run directory, a directory "
                   "of run directories (one group), or NAME=DIR,DIR,...")
    c.add_argument("--at", type=_bounded("--at", 1, 10**9), nargs="+", metavar="N",
                   default=[1000, 2100, 10530], help="evaluation counts of the table "
                   "(default 1000 2100 10530)")
    c.add_argument("--title", default="", help="the figure's title")
    c.add_argument("--out", help="the figure to write (.png; needs the [plot] extra)")
    c.set_defaults(func=commands.compare)


def _add_serve(sub: Any) -> None:
    """`serve`'s arguments."""
    s = sub.add_parser("serve", help="start the browser lab")
    s.add_argument("--host", default="127.0.0.1", help="address to listen on (default "
                   "127.0.0.1; any other requires a token, see --token)")
    s.add_argument("--token", help="require this token of every visitor; the address "
                   "printed at start carries it (?token=...). At least 16 letters, digits or "
                   "- . _ ~. Default: $CREEPTURE_LAB_TOKEN if set, else a new one on any "
                   "host but loopback (which stays open)")
    s.add_argument("--port", type=_bounded("--port", 0, 65535), default=8080)
    s.add_argument("--config", help=f"a preset ({', '.join(PRESETS)}; default lab, the "
                   "paper's creature evolved by HybrID) or a config YAML file")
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
    s.set_defaults(func=commands.serve)


def build_parser() -> argparse.ArgumentParser:
    """The command line, one subcommand at a time."""
    p = _Parser(prog="creepture-lab", description="Evolve CPG-driven Creeptures (2014 paper) "
                "headless, or in the browser lab.")
    p.add_argument("--version", action="version", version=f"creepture-lab {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _add_evolve(sub)
    _add_experiment(sub)
    _add_replay(sub)
    _add_adapt(sub)
    _add_pick(sub)
    _add_bench(sub)
    _add_render(sub)
    _add_compare(sub)
    _add_serve(sub)
    return p
