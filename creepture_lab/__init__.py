"""Creepture Lab: evolve CPG-driven modular crawlers (Creepture, 2014) from Python, the
command line or a browser lab.

The public API is what this package exports (``__all__``); the modules behind it are the
implementation. In five lines::

    import creepture_lab as cl

    config = cl.load_config("paper").with_value("body.segments", 2)
    with cl.Evolution(config, cl.make_evaluator(workers=2), "runs/mine") as run:
        run.run(on_generation=lambda stats: print(stats.generation, stats.best_fitness))
    print(cl.simulate([run.best.genome], config, times=(20.0, 60.0))[0].distances)

The model (the paper's symbols): ``num = 2 * segments`` CPGs, one per joint; a genome holds
the weights ``w_ij`` in {-1, 0, 1} and each CPG's initial state ``u1, v1, u2, v2``; the CPGs
follow eqs. 1-5 with Table 1's ``tau, tau', beta, w0, ue, m1, m2``; fitness is eq. 6,
``distance - gamma * energy / num``; the GA is Table 2's. With ``search.algorithm:
map-elites`` a run keeps a map of gaits instead, the best genome of every kind of gait
(``Repertoire`` reads it; docs/qd.md); ``random`` samples (the baseline) and ``cma-es``
adapts a distribution (``CMAES``). With ``genome.encoding: wave`` the genes are a 2-segment
genome copied along the body (``grow``).
"""

__version__ = "0.2.0"

from .errors import ConfigError, CreeptureError, GenomeError, RunError, RunLockedError
from .model.config import (
    ALGORITHMS,
    ENCODINGS,
    LAB_PRESET,
    MAX_POPULATION,
    MAX_SEGMENTS,
    PRESETS,
    RESTARTS,
    SWITCH_FROM,
    WAVE_STATES,
    BodyConfig,
    CPGConfig,
    FitnessConfig,
    GAConfig,
    GenomeConfig,
    LabConfig,
    SearchConfig,
    WorldConfig,
    field_info,
    load_config,
    preset_text,
)
from .model.cpg import CPGBatch, trace
from .model.descriptors import DESCRIPTORS, Descriptor
from .model.encoding import grow
from .model.fitness import Trial, fitness_measures, register_fitness
from .model.fitness import resolve as resolve_measure
from .model.genome import Genome, SavedGenome, load_genome
from .model.numerics import machine, machine_note
from .model.physics import ENGINES, TERRAINS, Layout, Terrain, check_engine
from .model.simulation import Evaluation, simulate
from .runs.changes import Change, describe_changes, describe_stretch, read_changes, stretch_file
from .runs.evaluation import (
    Evaluator,
    LocalEvaluator,
    ProcessEvaluator,
    make_evaluator,
    stop_pool,
    worker_pool,
)
from .runs.lifecycle import Stopped, check_stop, stop_on_signals, stop_requested, wait_for_stop
from .runs.pinning import restart_pinned_for
from .runs.progress import ProgressBar
from .runs.run import (
    Ancestor,
    Evolution,
    GenerationStats,
    LastPopulation,
    Population,
    StretchBest,
    history_csv,
    last_population,
    read_history,
)
from .runs.rundir import RunLock, read_records, read_steering
from .runs.runner import LabRunner, Snapshot, Status, StretchSummary, reset_keys
from .search.cma_es import CMAES
from .search.ga import GeneticAlgorithm, Lineage, diversity
from .search.repertoire import Repertoire
from .workflows.adapt import ADAPT_DEFAULTS, Adaptation, AdaptDefaults, Attempt, Recovery, recover
from .workflows.bench import run_bench
from .workflows.compare import Curve, Group, plot_groups, read_groups, table_of_groups, values_at
from .workflows.experiment import PAPER_TABLE3, replay_distances, run_experiment
from .workflows.pick import (
    PICK_DEFAULTS,
    PICK_FILE,
    Candidate,
    Pick,
    PickDefaults,
    pick_config,
    pick_sturdiest,
    save_pick,
)
from .workflows.render import render, render_gif
from .workflows.spread import Spread, jitter_spread

__all__ = [
    "ADAPT_DEFAULTS",
    "ALGORITHMS",
    "CMAES",
    "DESCRIPTORS",
    "ENCODINGS",
    "ENGINES",
    "LAB_PRESET",
    "MAX_POPULATION",
    "MAX_SEGMENTS",
    "PAPER_TABLE3",
    "PICK_DEFAULTS",
    "PICK_FILE",
    "PRESETS",
    "RESTARTS",
    "SWITCH_FROM",
    "TERRAINS",
    "WAVE_STATES",
    "AdaptDefaults",
    "Adaptation",
    "Ancestor",
    "Attempt",
    "BodyConfig",
    "CPGBatch",
    "CPGConfig",
    "Candidate",
    "Change",
    "ConfigError",
    "CreeptureError",
    "Curve",
    "Descriptor",
    "Evaluation",
    "Evaluator",
    "Evolution",
    "FitnessConfig",
    "GAConfig",
    "GenerationStats",
    "GeneticAlgorithm",
    "Genome",
    "GenomeConfig",
    "GenomeError",
    "Group",
    "LabConfig",
    "LabRunner",
    "LastPopulation",
    "Layout",
    "Lineage",
    "LocalEvaluator",
    "Pick",
    "PickDefaults",
    "Population",
    "ProcessEvaluator",
    "ProgressBar",
    "Recovery",
    "Repertoire",
    "RunError",
    "RunLock",
    "RunLockedError",
    "SavedGenome",
    "SearchConfig",
    "Snapshot",
    "Spread",
    "Status",
    "Stopped",
    "StretchBest",
    "StretchSummary",
    "Terrain",
    "Trial",
    "WorldConfig",
    "__version__",
    "check_engine",
    "check_stop",
    "describe_changes",
    "describe_stretch",
    "diversity",
    "field_info",
    "fitness_measures",
    "grow",
    "history_csv",
    "jitter_spread",
    "last_population",
    "load_config",
    "load_genome",
    "machine",
    "machine_note",
    "make_evaluator",
    "pick_config",
    "pick_sturdiest",
    "plot_groups",
    "preset_text",
    "read_changes",
    "read_groups",
    "read_history",
    "read_records",
    "read_steering",
    "recover",
    "register_fitness",
    "render",
    "render_gif",
    "replay_distances",
    "reset_keys",
    "resolve_measure",
    "restart_pinned_for",
    "run_bench",
    "run_experiment",
    "save_pick",
    "simulate",
    "stop_on_signals",
    "stop_pool",
    "stop_requested",
    "stretch_file",
    "table_of_groups",
    "trace",
    "values_at",
    "wait_for_stop",
    "worker_pool",
]


_DEPRECATED = {"LabEngine": "LabRunner"}  # old public name -> its new one (one release)


def __getattr__(name: str) -> object:
    if name in _DEPRECATED:
        import warnings

        warnings.warn(f"creepture_lab.{name} is deprecated: use {_DEPRECATED[name]}",
                      DeprecationWarning, stacklevel=2)
        return globals()[_DEPRECATED[name]]
    raise AttributeError(f"module 'creepture_lab' has no attribute {name!r}")
