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
(``Repertoire`` reads it; docs/qd.md).
"""

__version__ = "0.2.0"

from .adapt import ADAPT_DEFAULTS, Adaptation, AdaptDefaults, Attempt, Recovery, recover
from .animation import render, render_gif
from .bench import run_bench
from .changes import Change, describe_changes, describe_stretch, read_changes, stretch_file
from .config import (
                     MAX_POPULATION,
                     MAX_SEGMENTS,
                     PRESETS,
                     BodyConfig,
                     CPGConfig,
                     FitnessConfig,
                     GAConfig,
                     LabConfig,
                     SearchConfig,
                     WorldConfig,
                     field_info,
                     load_config,
                     preset_text,
)
from .cpg import CPGBatch, trace
from .descriptors import DESCRIPTORS, Descriptor
from .engine import LabEngine, Snapshot, Status, StretchSummary, reset_keys
from .errors import ConfigError, CreeptureError, GenomeError, RunError
from .evaluation import (
                     Evaluator,
                     LocalEvaluator,
                     ProcessEvaluator,
                     make_evaluator,
                     stop_pool,
                     worker_pool,
)
from .experiment import PAPER_TABLE3, replay_distances, run_experiment
from .ga import GeneticAlgorithm, Lineage, diversity
from .genome import Genome, SavedGenome, load_genome
from .lifecycle import Stopped, stop_on_signals
from .measures import Trial, fitness_measures, register_fitness
from .measures import resolve as resolve_measure
from .physics import ENGINES, TERRAINS, Layout, Terrain, check_engine
from .progress import ProgressBar
from .repertoire import Repertoire
from .run import (
                     Ancestor,
                     Evolution,
                     GenerationStats,
                     Population,
                     StretchBest,
                     history_csv,
                     read_history,
)
from .rundir import RunLock, read_records, read_steering
from .simulation import Evaluation, simulate

__all__ = [
                     "ADAPT_DEFAULTS",
                     "DESCRIPTORS",
                     "ENGINES",
                     "MAX_POPULATION",
                     "MAX_SEGMENTS",
                     "PAPER_TABLE3",
                     "PRESETS",
                     "TERRAINS",
                     "AdaptDefaults",
                     "Adaptation",
                     "Ancestor",
                     "Attempt",
                     "BodyConfig",
                     "CPGBatch",
                     "CPGConfig",
                     "Change",
                     "ConfigError",
                     "CreeptureError",
                     "Descriptor",
                     "Evaluation",
                     "Evaluator",
                     "Evolution",
                     "FitnessConfig",
                     "GAConfig",
                     "GenerationStats",
                     "GeneticAlgorithm",
                     "Genome",
                     "GenomeError",
                     "LabConfig",
                     "LabEngine",
                     "Layout",
                     "Lineage",
                     "LocalEvaluator",
                     "Population",
                     "ProcessEvaluator",
                     "ProgressBar",
                     "Recovery",
                     "Repertoire",
                     "RunError",
                     "RunLock",
                     "SavedGenome",
                     "SearchConfig",
                     "Snapshot",
                     "Status",
                     "Stopped",
                     "StretchBest",
                     "StretchSummary",
                     "Terrain",
                     "Trial",
                     "WorldConfig",
                     "__version__",
                     "check_engine",
                     "describe_changes",
                     "describe_stretch",
                     "diversity",
                     "field_info",
                     "fitness_measures",
                     "history_csv",
                     "load_config",
                     "load_genome",
                     "make_evaluator",
                     "preset_text",
                     "read_changes",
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
                     "run_bench",
                     "run_experiment",
                     "simulate",
                     "stop_on_signals",
                     "stop_pool",
                     "stretch_file",
                     "trace",
                     "worker_pool",
]
