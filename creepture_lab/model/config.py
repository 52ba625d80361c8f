"""The lab's configuration: typed, frozen dataclasses, loaded and validated in one place.

Every default is the paper's (Tables 1 and 2) or, where the paper is silent, the original
implementation's (see model.md). Each field's metadata holds its allowed range, a one-line
help text and whether changing it needs a new population (``reset``); the CLI, the loaders
and the lab all validate through :func:`LabConfig.from_dict` / :meth:`LabConfig.with_value`.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
from dataclasses import dataclass, field, fields
from importlib import resources
from pathlib import Path
from typing import Any, ClassVar

from ..errors import ConfigError
from . import damage
from .yamlio import dump_yaml, load_yaml, read_text

MAX_SEGMENTS = 64
TERRAINS = ("flat", "slope", "steps", "rough")
FEEDBACK_FORMS = ("none", "contact", "contact_events", "joint_angle", "joint_position",
                  "contact_reset")  # feedback.py's forms
DRIVES = ("speed", "servo")  # how Output_i drives a joint's motor (simulation.py)
MAX_POPULATION = 10_000
DESCRIPTORS = ("front_duty", "back_duty", "frequency", "height", "swing")  # see descriptors.py
MAX_GENERATIONS = 1_000_000
MAX_CELLS = 10_000  # a map-elites grid's cells: each holds a whole genome
ALGORITHMS = ("ga", "map-elites", "random", "cma-es")  # search/interface.py
ENCODINGS = ("direct", "wave")  # model/encoding.py
WAVE_STATES = ("linear", "alternate")  # a wave genome's initial-state rule (encoding.py)
SWITCH_FROM = ("population", "best")  # HybrID: what the direct genes start from
EMITTERS = ("mutation", "crossover", "cma-mae")  # how map-elites makes children (mapelites.py)
RESTARTS = ("none", "random", "best")  # what cma-es does when it stalls (search/cma_es.py)
# A config file's search section written before the emitter keys existed (every run
# directory's config.yaml, checkpoint, archive.npz and genome file list each key of the
# section) holds all of these and none of LEGACY_EMITTER's keys: it meant these values.
SEARCH_KEYS_BEFORE_EMITTER = ("algorithm", "descriptor_x", "descriptor_y", "cells_x", "cells_y",
                              "batch", "initial", "qd_offset")
LEGACY_EMITTER = {"emitter": "mutation", "tournament": 1}
NUMERICS = ("portable", "native")  # model/numerics.py
# Likewise a world section listing all of these and no ``numerics`` was written before the
# key existed: its results were computed with the machine's own numerics.
# (Its first six keys: later keys came and a file lists only those of its day.)
WORLD_KEYS_BEFORE_NUMERICS = ("gravity", "step", "iterations", "position_iterations",
                              "ground_friction", "ground_half_length")
# A config written in full (a world section listing those keys) with no genome.wave_states
# was written while linear was the only rule, then the default: its genomes grow by it.
LEGACY_WAVE_STATES = "linear"


def _num(default: float, lo: float, hi: float, doc: str, *, lo_open: bool = False,
         reset: bool = False) -> Any:
    return field(default=default, metadata=dict(lo=lo, hi=hi, lo_open=lo_open, doc=doc,
                                                reset=reset))


def _choice(default: str, choices: tuple[str, ...], doc: str, *, reset: bool = False) -> Any:
    return field(default=default, metadata=dict(choices=choices, doc=doc, reset=reset))


def _name(default: str, doc: str) -> Any:
    """A dotted Python name (or empty): a registered fitness measure, a module to import."""
    return field(default=default, metadata=dict(name=True, doc=doc, reset=False))


def _damage_field(doc: str) -> Any:
    """A damage spec (damage.py): a string, or a list of items in YAML."""
    return field(default="", metadata=dict(damage=True, doc=doc, reset=False))


_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*")


@dataclass(frozen=True)
class CPGConfig:
    """Table 1: the Matsuoka oscillator constants shared by every CPG."""

    tau: float = _num(0.6, 0.0, 100.0, "time constant tau of u (s)", lo_open=True)
    tau_prime: float = _num(0.6, 0.0, 100.0, "time constant tau' of v, the adaptation (s)",
                            lo_open=True)
    beta: float = _num(5.5, 0.0, 100.0, "adaptation strength beta")
    w0: float = _num(2.0, 0.0, 100.0, "mutual inhibition w0 between a CPG's two neurons")
    ue: float = _num(1.0, -100.0, 100.0, "tonic input ue")
    m1: float = _num(700.0, 0.0, 10_000.0, "output gain m1 of the extensor y1 (eq. 5)")
    m2: float = _num(700.0, 0.0, 10_000.0, "output gain m2 of the flexor y2 (eq. 5)")
    feedback: str = _choice("none", FEEDBACK_FORMS,
                            "sensory feedback into the CPGs (beyond the paper): contact (a "
                            "level while a foot touches), contact_events (decaying pulses at "
                            "touch-down and lift-off), joint_angle (a stretch reflex with a "
                            "washout), joint_position (one without), contact_reset (a "
                            "touch-down resets the CPG's phase)")
    feedback_gain: float = _num(0.1, -10.0, 10.0, "gain k of the feedback")
    feedback_gains: str = _choice("shared", ("shared", "evolved", "evolved_from_zero"),
                                  "shared: every CPG's feedback has gain k; evolved: CPG i's "
                                  "has k * w_ii, its genome's otherwise unused self-weight, "
                                  "so evolution turns feedback on (+-k) or off per CPG; "
                                  "evolved_from_zero: the same, every w_ii 0 at the start")
    feedback_tau: float = _num(0.1, 0.0, 10.0, "decay time of a contact event's pulse (s)",
                               lo_open=True)


@dataclass(frozen=True)
class GAConfig:
    """Table 2 and the GA choices the paper leaves open."""

    population: int = _num(100, 2, MAX_POPULATION, "population size")
    generations: int = _num(150, 1, MAX_GENERATIONS, "maximum number of generations")
    elites: int = _num(30, 1, MAX_POPULATION - 1, "elites kept unchanged each generation")
    crossover_rate: float = _num(0.7, 0.0, 1.0, "probability that a non-elite is crossed")
    mutation_rate: float = _num(0.05, 0.0, 1.0, "per-gene mutation probability")
    mutation_range: float = _num(0.01, 0.0, 2.0, "largest step of a state mutation (+-)")
    crossover: str = _choice("npoint", ("npoint", "uniform", "original"),
                             "crossover kind: npoint (the paper), uniform (each gene a coin "
                             "toss), original (each gene copied from the elite with the "
                             "original's coin, 1 - 1/int(1/(1 - crossover_rate)))")
    points: int = _num(2, 1, 64, "cut points of the N-point crossover")
    mutation: str = _choice("paper", ("paper", "original"),
                            "state mutation: paper (a uniform step in +-mutation_range) or "
                            "original (x + s * mutation_range * x, a random sign s)")
    state_grid: float = _num(0.0, 0.0, 0.5, "initial states drawn on this grid in (-1, 1) "
                             "(0: continuous; the original: 0.001)")
    seed: int = _num(0, 0, 2**63 - 1, "seed of the GA's random generator", reset=True)
    elite_fitness: str = _choice("latest", ("latest", "worst"),
                                 "an elite scored again (a fitness drawn each generation): "
                                 "latest (its new score) or worst (the worst of all its "
                                 "scores, so a lucky draw does not keep it)")


@dataclass(frozen=True)
class BodyConfig:
    """The creature as the original program built it (model.md, Body), and the engine that
    simulates it. Frictions mix as Box2D mixes them (sqrt(f1 * f2)) in either engine."""

    engine: str = _choice("pymunk", ("pymunk", "box2d"),
                          "physics engine: pymunk, or box2d (the original's; needs the "
                          "[box2d] extra)", reset=True)
    segments: int = _num(4, 1, MAX_SEGMENTS, "number of segments (modules)", reset=True)
    beam_width: float = _num(4.0, 0.0, 100.0, "beam box width B", lo_open=True)
    beam_height: float = _num(2.0, 0.0, 100.0, "beam box height", lo_open=True)
    radius: float = _num(2.0, 0.0, 100.0, "circle radius R", lo_open=True)
    joint_inset: float = _num(0.25, 0.0, 50.0, "beam's joint anchor in from the beam's end")
    joint_offset: float = _num(1.0, 0.0, 100.0, "circle's joint anchor J from its centre")
    circle_spacing: float = _num(3.25, 0.0, 100.0, "beam centre to circle centre at the start "
                                 "(before the original's truncation to integers)",
                                 lo_open=True)
    pitch: float = _num(11.5, 0.0, 1000.0, "beam to beam at the start (before truncation)",
                        lo_open=True)
    joint_limit: float = _num(90.0, 0.0, 180.0, "joint limit (+- degrees)", lo_open=True)
    motor_torque: float = _num(500.0, 0.0, 1e7, "motor maximum torque")
    friction: float = _num(1.0, 0.0, 100.0, "friction of the creature's parts")
    first_beam_friction: float = _num(1.0, 0.0, 100.0, "friction of the tail's beam (the "
                                      "original left it at Box2D's default, 0.2)")
    density: float = _num(1.0, 0.0, 1000.0, "density of every shape", lo_open=True)
    drive: str = _choice("speed", DRIVES,
                         "how Output_i drives joint i: speed (the paper's: motor speed = "
                         "Output_i) or servo (a target angle, theta* = limit tanh(Output_i / "
                         "servo_span), motor speed = servo_gain (theta* - theta))")
    servo_gain: float = _num(10.0, 0.0, 1000.0, "servo drive: motor speed per radian of "
                             "error (1/s)", lo_open=True)
    servo_span: float = _num(150.0, 0.0, 10_000.0, "servo drive: the Output_i (rad/s) at "
                             "which the target is tanh(1) = 76 % of the joint limit",
                             lo_open=True)
    damage: str = _damage_field("damage to the body (beyond the paper): comma-separated "
                                "dead:J (a motor gives no torque), stuck:J or stuck:J@DEG "
                                "(a joint seized), lost:S (a segment's motors); joints and "
                                "segments from 1; empty: none")


@dataclass(frozen=True)
class WorldConfig:
    """The world the creature lives in: gravity, time step, solver and ground."""

    gravity: float = _num(-9.8, -1000.0, 1000.0, "gravity (y)")
    step: float = _num(1 / 60, 0.0, 0.1, "physics and CPG time step dt (s)", lo_open=True)
    iterations: int = _num(8, 1, 1000, "velocity iterations of the solver per step "
                           "(Box2D's, as the original; pymunk's iterations)")
    position_iterations: int = _num(3, 1, 1000, "position iterations per step (Box2D; in "
                                    "pymunk, joint position passes while the start settles)")
    ground_friction: float = _num(1.0, 0.0, 100.0, "friction of the ground")
    ground_half_length: float = _num(1500.0, 1.0, 1e6, "the ground spans x in +-this")
    terrain: str = _choice("flat", TERRAINS,
                           "the ground ahead of (and behind) the starting pad", reset=True)
    slope_angle: float = _num(5.0, -45.0, 45.0, "slope terrain: angle (degrees, + is uphill)",
                              reset=True)
    stair_height: float = _num(0.5, -10.0, 10.0, "steps terrain: height of each step "
                               "(+ is up)", reset=True)
    stair_spacing: float = _num(10.0, 0.5, 1000.0, "steps terrain: run of each step",
                                reset=True)
    rough_amplitude: float = _num(1.0, 0.0, 20.0, "rough terrain: height of its highest bump",
                                  reset=True)
    rough_wavelength: float = _num(8.0, 1.0, 1000.0, "rough terrain: typical bump length",
                                   reset=True)
    terrain_seed: int = _num(0, 0, 2**63 - 1, "rough terrain: seed of its bumps", reset=True)
    terrain_draw: str = _choice("fixed", ("fixed", "random"),
                                "fixed: evolve on terrain_seed; random: each generation draws "
                                "its terrain seed, the same for all its members", reset=True)
    # the default for new work; a config written before the key existed means native
    numerics: str = _choice("portable", NUMERICS,
                            "portable: the lab's arithmetic gives the same bits on every "
                            "machine (docs/numerics.md); native: numpy's, BLAS's and libm's "
                            "as the CPU picks them (files made before 2026-12)")


@dataclass(frozen=True)
class FitnessConfig:
    """Eq. 6: fitness = distance - gamma * energy / num, over a window of simulated time."""

    seconds: float = _num(20.0, 0.0, 3600.0, "fitness window (simulated s)", lo_open=True)
    gamma: float = _num(0.01, 0.0, 1000.0, "energy penalty gamma")
    distance: str = _choice("head", ("head", "com"),
                            "distance of the head circle (paper) or the centre of mass")
    energy: str = _choice("drive", ("drive", "mechanical"),
                          "sum of |y2 - y1| (paper) or of |torque * joint speed| * dt")
    windows: int = _num(1, 1, 100, "equal parts of the window; fitness = parts x the worst "
                        "part's eq. 6 (1: the paper)")
    window: str = _choice("fixed", ("fixed", "random"),
                          "fixed (the paper), or random: each generation draws its window "
                          "length in [min_seconds, seconds], the same for all its members, "
                          "and fitness is scaled to seconds")
    min_seconds: float = _num(20.0, 0.0, 3600.0, "shortest random window (s)", lo_open=True)
    scale: float = _num(1.0, 0.0, 1e6, "factor on the fitness (a random window's generation "
                        "sets it to seconds / its window)", lo_open=True)
    measure: str = _name("eq6", "the fitness measure: eq6 (the paper's), or one registered "
                         "with creepture_lab.register_fitness")
    plugin: str = _name("", "module that registers the measure, imported wherever it is "
                        "evaluated (workers and cluster included); empty: none")
    jitters: int = _num(0, 0, 100, "robust fitness: also evaluate this many copies with "
                        "initial states moved by up to jitter, and score the genome by a low "
                        "quantile of them all (0: off, the paper)")
    jitter: float = _num(1e-9, 0.0, 0.1, "robust fitness: how far each initial state of a "
                         "copy moves (uniform in +-jitter)", lo_open=True)
    jitter_quantile: float = _num(0.0, 0.0, 0.5, "robust fitness: the quantile of the "
                                  "fitnesses that scores the genome (0: the worst)")
    jitter_draw: str = _choice("fixed", ("fixed", "random"),
                               "robust fitness: fixed: a genome's copies come from its own "
                               "bits and jitter_seed, the same every generation; random (the "
                               "GA): each generation draws a jitter_seed, so the copies change "
                               "and the elites are scored again")
    jitter_seed: int = _num(0, 0, 2**63 - 1, "robust fitness: mixed into the draw of each "
                            "genome's copies (0: the genome's bits alone)")
    jitters_from: int = _num(0, 0, 100000, "robust fitness: the first generation (as "
                             "history.csv counts) scored with the copies; the earlier ones "
                             "are scored plain (0 or 1: every generation; no copies: nothing)")


@dataclass(frozen=True)
class SearchConfig:
    """The search: the paper's GA, or MAP-Elites (Mouret and Clune 2015), which keeps the
    best genome of each cell of a grid over two behaviour descriptors (docs/qd.md).
    MAP-Elites takes its mutation (``ga.mutation``, ``mutation_rate``, ``mutation_range``,
    ``state_grid``), its seed and its number of generations from the ``ga`` section."""

    algorithm: str = _choice("ga", ALGORITHMS,
                             "ga: the paper's genetic algorithm; map-elites: a map of the "
                             "best gait of every kind (needs the [qd] extra); random: random "
                             "sampling, the baseline (the GA's elites kept, the rest drawn "
                             "afresh); cma-es: CMA-ES with margin for the ternary weights "
                             "(Hamano et al. 2022)", reset=True)
    descriptor_x: str = _choice("front_duty", DESCRIPTORS,
                                "map-elites: the behaviour descriptor along the grid's "
                                "first axis (I of a cell I,J)", reset=True)
    descriptor_y: str = _choice("back_duty", DESCRIPTORS,
                                "map-elites: the descriptor along the second axis (J)",
                                reset=True)
    cells_x: int = _num(10, 1, 1000, "map-elites: cells along the first axis", reset=True)
    cells_y: int = _num(10, 1, 1000, "map-elites: cells along the second axis", reset=True)
    batch: int = _num(100, 1, MAX_POPULATION, "map-elites: children of elites evaluated "
                      "per generation, after the first")
    # the defaults: the emitter the pilots chose (docs/notebook.md, issue 25); a config
    # written before these keys existed means LEGACY_EMITTER (from_dict)
    emitter: str = _choice("crossover", EMITTERS,
                           "map-elites: how children are made: mutation (a mutant of one "
                           "elite), crossover (two elites crossed by the GA's ga.crossover, "
                           "then mutated) or cma-mae (CMA-ES instances ranking by improvement "
                           "of the cells' thresholds; Fontaine and Nikolaidis 2023)")
    tournament: int = _num(4, 1, MAX_CELLS, "map-elites: each parent is the fittest of this "
                           "many elites drawn uniformly (1: uniform choice)")
    initial: int = _num(100, 1, MAX_POPULATION, "map-elites: random genomes evaluated in "
                        "the first generation")
    qd_offset: float = _num(-100.0, -1e6, 1e6, "map-elites: the QD score is the sum over "
                            "filled cells of fitness - qd_offset (set it below any fitness, "
                            "so every new cell adds to it)", reset=True)
    emitters: int = _num(5, 1, 1000, "map-elites cma-mae: CMA-ES instances sharing each "
                         "generation's batch")
    patience: int = _num(1, 1, 100_000, "map-elites cma-mae: a CMA-ES instance whose genomes "
                         "beat no cell's threshold for this many generations in a row starts "
                         "again at another elite (1: pyribs' no_improvement rule)")
    fitness_emitters: int = _num(0, 0, 1000, "map-elites cma-mae: of the search.emitters "
                                 "instances, this many rank their genomes by fitness (CMA-ME's "
                                 "optimizing emitters) and restart only when converged",
                                 reset=True)
    # 0.1: the pilot's choice at the GA's budget (docs/notebook.md, issue 34)
    learning_rate: float = _num(0.1, 0.0, 1.0, "map-elites cma-mae: alpha, how far a cell's "
                                "threshold moves towards a genome that beats it (1: CMA-ME)",
                                lo_open=True)
    sigma: float = _num(0.3, 0.0, 2.0, "cma-es, cma-mae: the initial step size (genes lie in "
                        "[-1, 1])", lo_open=True, reset=True)
    cma_population: int = _num(0, 0, MAX_POPULATION, "cma-es: genomes a generation (0: "
                               "its default, 4 + 3 ln(genes), at least 2 x workers)",
                               reset=True)
    restart: str = _choice("none", RESTARTS,
                           "cma-es: when the distribution stalls (no better genome for 10 + "
                           "30 genes / population generations, or cmaes' own stop): none "
                           "goes on with it; random starts a new one at a random genome, "
                           "best at the run's best, each with step sigma", reset=True)
    stall_generations: int = _num(0, 0, MAX_GENERATIONS, "cma-es restarts: generations with "
                                  "no better genome before a distribution has stalled (0: "
                                  "10 + 30 genes / population)", reset=True)


@dataclass(frozen=True)
class GenomeConfig:
    """What a search evolves (model/encoding.py)."""

    encoding: str = _choice("direct", ENCODINGS,
                            "direct: every weight and state (the paper; grows with the body); "
                            "wave: a 2-segment genome copied along the body (32 genes at any "
                            "length)", reset=True)
    wave_states: str = _choice("alternate", WAVE_STATES,
                               "wave: each segment's initial states from the 2-segment "
                               "genome's a and b; alternate gives a, b, a, b, ...; linear "
                               "runs from a (the tail) to b (the head)", reset=True)
    switch_after: int = _num(0, 0, MAX_GENERATIONS, "wave, with the ga or cma-es: generations "
                             "of wave genes, after which the search goes on with direct genes "
                             "(HybrID: the GA's whole population expanded, CMA-ES' mean at "
                             "the wave best); 0: wave genes throughout",
                             reset=True)
    switch_from: str = _choice("population", SWITCH_FROM,
                               "HybrID (switch_after): what the direct GA starts from; "
                               "population: the whole wave population, with its fitness; best: "
                               "a fresh random population with the wave genes' best as member 0",
                               reset=True)
    switch_patience: int = _num(0, 0, MAX_GENERATIONS, "HybrID (switch_after): switch sooner, "
                                "once the wave genes' best has not improved for this many "
                                "generations; 0: at switch_after only", reset=True)
    switch_sigma: float = _num(0.0, 0.0, 2.0, "HybrID with cma-es (switch_after): the direct "
                               "CMA-ES' initial step size around the wave best; 0: "
                               "search.sigma", reset=True)


def _written_in_full(data: dict[str, Any]) -> bool:
    """A config a run or genome file wrote (every key of its day), not one a user wrote."""
    world = data.get("world")
    return isinstance(world, dict) and all(k in world for k in WORLD_KEYS_BEFORE_NUMERICS)


_SECTIONS: dict[str, type] = {"cpg": CPGConfig, "ga": GAConfig, "body": BodyConfig,
                              "world": WorldConfig, "fitness": FitnessConfig,
                              "search": SearchConfig, "genome": GenomeConfig}


def _check_value(key: str, meta: dict[str, Any], kind: type, value: Any) -> Any:
    """Validate one leaf value against its field's type and range; return it normalised."""
    if "choices" in meta:
        if not isinstance(value, str) or value not in meta["choices"]:
            raise ConfigError(f"{key} must be one of {', '.join(meta['choices'])}; got {value!r}")
        return value
    if meta.get("damage"):
        return damage.normalise(value)
    if meta.get("name"):
        if not isinstance(value, str) or (value and not _NAME.fullmatch(value)) or \
                len(value) > 200:
            raise ConfigError(f"{key} must be a Python name (letters, digits, _ and dots); "
                              f"got {value!r}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{key} must be a number; got {type(value).__name__} {value!r}")
    if kind is int:
        if isinstance(value, float):
            if not value.is_integer():
                raise ConfigError(f"{key} must be an integer; got {value!r}")
            value = int(value)
    else:
        value = float(value)
        if not math.isfinite(value):
            raise ConfigError(f"{key} must be a finite number; got {value!r}")
    lo, hi = meta["lo"], meta["hi"]
    below = value <= lo if meta["lo_open"] else value < lo
    if below or value > hi:
        left = "(" if meta["lo_open"] else "["
        raise ConfigError(f"{key} must be in {left}{lo:g}, {hi:g}]; got {value!r}")
    return value


def _build_section(name: str, cls: type, data: Any) -> Any:
    if not isinstance(data, dict):
        raise ConfigError(f"section {name} must be a mapping of keys to values")
    known = {f.name: f for f in fields(cls)}
    values = {}
    for key, value in data.items():
        if key not in known:
            raise ConfigError(f"unknown key {name}.{key} (known: {', '.join(known)})")
        f = known[key]
        values[key] = _check_value(f"{name}.{key}", dict(f.metadata), _kind(f), value)
    return cls(**values)


def _kind(f: dataclasses.Field[Any]) -> type:
    """A field's class: annotations are strings here (PEP 563)."""
    return {"int": int, "float": float, "str": str}[str(f.type)]


@dataclass(frozen=True)
class LabConfig:
    """The whole configuration: ``cpg`` (Table 1), ``ga`` (Table 2), ``body``, ``world``,
    ``fitness``, ``search``, ``genome``. The defaults are the ``paper`` preset."""

    cpg: CPGConfig = field(default_factory=CPGConfig)
    ga: GAConfig = field(default_factory=GAConfig)
    body: BodyConfig = field(default_factory=BodyConfig)
    world: WorldConfig = field(default_factory=WorldConfig)
    fitness: FitnessConfig = field(default_factory=FitnessConfig)
    search: SearchConfig = field(default_factory=SearchConfig)
    genome: GenomeConfig = field(default_factory=GenomeConfig)

    SECTIONS: ClassVar[dict[str, type]] = _SECTIONS

    def __post_init__(self) -> None:
        self._check_relations()

    def _check_relations(self) -> None:
        """Constraints between fields, which single-field ranges cannot express."""
        ga, body, cpg, fit, world = self.ga, self.body, self.cpg, self.fitness, self.world
        if ga.elites >= ga.population:
            raise ConfigError(f"ga.elites must be in [1, population - 1 = {ga.population - 1}];"
                              f" got {ga.elites}")
        if body.joint_inset >= body.beam_width / 2:
            raise ConfigError(f"body.joint_inset must be in [0, beam_width / 2 = "
                              f"{body.beam_width / 2:g}); got {body.joint_inset!r}")
        if min(cpg.tau, cpg.tau_prime) < 2 * world.step:
            raise ConfigError(f"cpg.tau and cpg.tau_prime must be at least 2 * world.step = "
                              f"{2 * world.step:g} for Euler integration to stay stable")
        if cpg.feedback == "contact_reset" and abs(cpg.feedback_gain) > 1.0:
            raise ConfigError(f"cpg.feedback_gain must be in [-1, 1] for contact_reset (the "
                              f"fraction of the way to the reset state); got "
                              f"{cpg.feedback_gain!r}")
        damage.check(body.damage, body.segments, body.joint_limit)
        if fit.seconds < world.step:
            raise ConfigError(f"fitness.seconds must be at least world.step = {world.step:g}")
        if not fit.measure:
            raise ConfigError("fitness.measure must name a measure (eq6: the paper's)")
        if fit.window == "random" and not world.step <= fit.min_seconds <= fit.seconds:
            raise ConfigError(f"fitness.min_seconds must be in [world.step, fitness.seconds = "
                              f"{fit.seconds:g}] for a random window; got {fit.min_seconds!r}")
        self._check_search()

    def _check_search(self) -> None:
        search = self.search
        if self.genome.switch_after and (self.genome.encoding != "wave"
                                         or search.algorithm not in ("ga", "cma-es")):
            raise ConfigError("genome.switch_after turns the wave genes into direct ones: it "
                              "needs genome.encoding wave and search.algorithm ga or cma-es "
                              "(or 0)")
        if self.genome.switch_sigma and (not self.genome.switch_after
                                         or search.algorithm != "cma-es"):
            raise ConfigError("genome.switch_sigma is the direct CMA-ES' step at HybrID's "
                              "switch: it needs genome.switch_after and search.algorithm "
                              "cma-es (or 0)")
        if search.stall_generations and (search.restart == "none"
                                         or search.algorithm != "cma-es"):
            raise ConfigError("search.stall_generations says when CMA-ES restarts: it needs "
                              "search.algorithm cma-es and search.restart random or best "
                              "(or 0)")
        if self.genome.switch_patience and not self.genome.switch_after:
            raise ConfigError("genome.switch_patience switches HybrID sooner: it needs "
                              "genome.switch_after (or 0)")
        if self.fitness.jitter_draw == "random" and search.algorithm != "ga":
            raise ConfigError("fitness.jitter_draw random draws the copies per generation of "
                              "the GA: it needs search.algorithm ga (or jitter_draw fixed)")
        if self.fitness.jitters_from > 1 and self.fitness.jitters and search.algorithm != "ga":
            raise ConfigError("fitness.jitters_from starts the robust fitness' copies late in "
                              "a GA run: it needs search.algorithm ga (or 0)")
        # whatever the search: a file or the lab may switch to map-elites later
        if search.fitness_emitters > search.emitters:
            raise ConfigError(f"search.fitness_emitters counts cma-mae instances: at most "
                              f"search.emitters ({search.emitters}); got "
                              f"{search.fitness_emitters}")
        if search.algorithm != "map-elites":
            return
        if self.genome.encoding != "direct":
            raise ConfigError("genome.encoding wave works with search.algorithm ga, random and "
                              "cma-es; a map-elites archive keeps whole genomes (direct)")
        if search.descriptor_x == search.descriptor_y:
            raise ConfigError(f"search.descriptor_x and search.descriptor_y must differ; both "
                              f"are {search.descriptor_x}")
        # fewer than 4 leave CMA-ES one parent and no rank-mu update (cmaes divides by 0)
        if search.emitter == "cma-mae" and search.batch < 4 * search.emitters:
            raise ConfigError(f"search.batch must be at least 4 x search.emitters for cma-mae "
                              f"(each CMA-ES instance needs 4 genomes a generation); got "
                              f"{search.batch} for {search.emitters}")
        if search.cells_x * search.cells_y > MAX_CELLS:
            raise ConfigError(f"search.cells_x * search.cells_y must be at most {MAX_CELLS}; "
                              f"got {search.cells_x} x {search.cells_y}")
        # An elite keeps its cell until a better one comes: its fitness must be comparable
        # with those of later generations, so nothing may be drawn per generation.
        if self.fitness.window != "fixed" or self.world.terrain_draw != "fixed":
            raise ConfigError("search.algorithm map-elites needs fitness.window and "
                              "world.terrain_draw fixed (elites of different generations "
                              "must be scored alike)")

    # --- derived values -------------------------------------------------------------------
    @property
    def num(self) -> int:
        """num = 2 * segments: the number of joints, and of CPGs."""
        return 2 * self.body.segments

    @property
    def fitness_ticks(self) -> int:
        """Ticks in the fitness window (20 s at 1/60 s: 1200)."""
        return max(1, round(self.fitness.seconds / self.world.step))

    def evaluation_key(self) -> tuple[Any, ...]:
        """What a cached fitness depends on: everything but the GA settings."""
        return (self.cpg, self.body, self.world, self.fitness)

    # --- dict / YAML ----------------------------------------------------------------------
    def to_dict(self) -> dict[str, dict[str, Any]]:
        """Every section and key, as plain values (what a config file holds)."""
        return {name: dataclasses.asdict(getattr(self, name)) for name in _SECTIONS}

    @classmethod
    def from_dict(cls, data: Any) -> LabConfig:
        """Validate and build from nested mappings; missing keys keep their defaults (but a
        search section written in full before ``search.emitter`` existed keeps the emitter
        it ran with, ``LEGACY_EMITTER``, and a world section written in full before
        ``world.numerics`` keeps ``native``, and one written in full before
        ``genome.wave_states`` keeps ``linear``), and anything wrong raises a one-line
        ConfigError naming the key and its range."""
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise ConfigError("a config must be a mapping with sections "
                              f"{', '.join(_SECTIONS)}")
        for name in data:
            if name not in _SECTIONS:
                raise ConfigError(f"unknown section {name!r} (known: {', '.join(_SECTIONS)})")
        if _written_in_full(data):  # an old file's config: what it ran with
            world, genome = data["world"], data.get("genome") or {}
            if "numerics" not in world:
                data = {**data, "world": {**world, "numerics": "native"}}
            if isinstance(genome, dict) and "wave_states" not in genome:
                data = {**data, "genome": {**genome, "wave_states": LEGACY_WAVE_STATES}}
        search = data.get("search")
        if isinstance(search, dict) and all(k in search for k in SEARCH_KEYS_BEFORE_EMITTER) \
                and not any(k in search for k in LEGACY_EMITTER):
            data = {**data, "search": {**search, **LEGACY_EMITTER}}  # an old run's config
        return cls(**{name: _build_section(name, sec, data[name])
                      for name, sec in _SECTIONS.items() if name in data})

    @classmethod
    def from_yaml(cls, text: str | bytes) -> LabConfig:
        """Parse (safely: size and nesting capped, no aliases) and validate a YAML config."""
        return cls.from_dict(load_yaml(text, "config"))

    def to_yaml(self) -> str:
        """The config as YAML, floats at full precision."""
        # every checkpoint holds it: a CMA-ES generation dumped it 3 times, 6 ms each. Kept
        # on the instance (frozen, so it never changes), not by value: 0.0 == -0.0
        text = self.__dict__.get("_yaml")
        if text is None:
            text = dump_yaml(self.to_dict())
            object.__setattr__(self, "_yaml", text)
        return text

    def value(self, key: str) -> Any:
        """The value of one dotted key (``"cpg.tau"``); a ConfigError if there is none."""
        section, _, name = key.partition(".")
        if section not in _SECTIONS or name not in {f.name for f in fields(_SECTIONS[section])}:
            raise ConfigError(f"unknown key {key}")
        return getattr(getattr(self, section), name)

    def with_value(self, key: str, value: Any) -> LabConfig:
        """A copy with one dotted key (``"cpg.tau"``) set, validated like a file would be."""
        return self.with_overrides({key: value})

    def with_overrides(self, overrides: dict[str, Any]) -> LabConfig:
        """A copy with several dotted keys set at once (checked together)."""
        data = self.to_dict()
        for key, value in overrides.items():
            section, _, name = key.partition(".")
            if section not in data or name not in data[section]:
                raise ConfigError(f"unknown key {key}")
            data[section][name] = value
        return LabConfig.from_dict(data)


PRESETS = ("paper", "original", "original-main", "lab")
"""Bundled configs: ``paper`` (the defaults: Tables 1 and 2 on the original body),
``original`` (the original program as it ran: motor gain 720, first-beam friction 0.2, its
GA operators), ``original-main`` (``original`` with its main program's 70 elites and
1900-tick window) and ``lab`` (``paper`` evolved by HybrID: wave genes, then direct genes
after 30 generations; what ``serve`` runs with no config)."""
LAB_PRESET = "lab"


def preset_text(name: str) -> str:
    """The YAML text of a bundled preset."""
    if name not in PRESETS:
        raise ConfigError(f"unknown preset {name!r} (presets: {', '.join(PRESETS)})")
    presets = resources.files("creepture_lab.model.presets")
    return presets.joinpath(f"{name}.yaml").read_text("utf-8")


def load_config(name_or_path: str | os.PathLike[str] | None) -> LabConfig:
    """A preset by name (``paper``, ``original``, ``original-main``) or a YAML file by path;
    None gives the defaults (``paper``). A file that exists wins over a preset's name."""
    if name_or_path is None:
        return LabConfig()
    path = Path(name_or_path)
    if not path.exists() and str(name_or_path) in PRESETS:
        return LabConfig.from_yaml(preset_text(str(name_or_path)))
    if not path.exists() and path.suffix == "" and os.sep not in str(name_or_path):
        raise ConfigError(f"no config file or preset named {str(name_or_path)!r} "
                          f"(presets: {', '.join(PRESETS)})")
    return LabConfig.from_yaml(read_text(path, "config", ConfigError))


def field_info(key: str) -> dict[str, Any]:
    """Range, help text and reset flag of a dotted key, for the CLI and the lab's controls."""
    section, _, name = key.partition(".")
    for f in fields(_SECTIONS[section]):
        if f.name == name:
            return dict(f.metadata) | {"default": f.default, "type": _kind(f)}
    raise ConfigError(f"unknown key {key}")
