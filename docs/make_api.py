"""Write docs/api.md from the public API's own docstrings (creepture_lab.__all__).

    python docs/make_api.py          # rewrite docs/api.md
    python docs/make_api.py --check  # exit 1 if docs/api.md is not what the code says

tests/test_api.py runs the check, so the page cannot drift from the code.
"""

from __future__ import annotations

import inspect
import sys
from pathlib import Path

import creepture_lab as cl

PAGE = Path(__file__).with_name("api.md")
GROUPS = [
    ("Configuration and presets", ["LabConfig", "CPGConfig", "GAConfig", "BodyConfig",
                                   "WorldConfig", "FitnessConfig", "SearchConfig",
                                   "GenomeConfig", "ALGORITHMS", "ENCODINGS", "WAVE_STATES",
                                   "SWITCH_FROM", "RESTARTS", "PRESETS", "LAB_PRESET",
                                   "load_config",
                                   "preset_text", "field_info", "MAX_SEGMENTS",
                                   "MAX_POPULATION"]),
    ("Genomes", ["Genome", "SavedGenome", "load_genome", "grow"]),
    ("The model: CPGs, physics, simulation", ["CPGBatch", "trace", "ENGINES", "TERRAINS",
                                              "check_engine",
                                              "Layout", "Terrain", "simulate", "Evaluation"]),
    ("A gait to share", ["render", "render_gif"]),
    ("The same bits on every machine", ["machine", "machine_note", "restart_pinned_for",
                                        "jitter_spread", "Spread"]),
    ("The sturdiest of a run's last genomes", ["pick_sturdiest", "pick_config", "save_pick",
                                               "Pick", "Candidate", "PICK_DEFAULTS",
                                               "PickDefaults", "PICK_FILE"]),
    ("Your own fitness", ["register_fitness", "fitness_measures", "resolve_measure", "Trial"]),
    ("The search", ["GeneticAlgorithm", "CMAES", "Lineage", "diversity"]),
    ("Comparing searches", ["read_groups", "table_of_groups", "plot_groups", "Group",
                            "Curve", "values_at"]),
    ("A map of gaits: MAP-Elites", ["Repertoire", "DESCRIPTORS", "Descriptor"]),
    ("Recovery from damage", ["recover", "Recovery", "Adaptation", "Attempt", "ADAPT_DEFAULTS",
                               "AdaptDefaults"]),
    ("Evaluation across processes or a cluster",
     ["Evaluator", "LocalEvaluator", "ProcessEvaluator", "make_evaluator", "worker_pool",
      "stop_pool"]),
    ("Runs", ["Evolution", "GenerationStats", "Population", "Ancestor", "history_csv",
              "read_history", "read_records", "read_steering", "RunLock", "last_population",
              "LastPopulation"]),
    ("The paper's experiment and the benchmark", ["run_experiment", "replay_distances",
                                                  "PAPER_TABLE3", "run_bench"]),
    ("Settings changed mid-run", ["Change", "read_changes", "describe_changes", "StretchBest",
                                  "describe_stretch", "stretch_file"]),
    ("The lab's engine", ["LabRunner", "Snapshot", "Status", "StretchSummary", "reset_keys"]),
    ("Stopping cleanly", ["stop_on_signals", "Stopped", "check_stop", "stop_requested",
                          "wait_for_stop", "ProgressBar"]),
    ("Errors", ["CreeptureError", "ConfigError", "GenomeError", "RunError", "RunLockedError"]),
]


def _summary(obj: object) -> str:
    doc = inspect.getdoc(obj) or ""
    return doc.split("\n\n")[0].replace("\n", " ").strip()


def _entry(name: str) -> str:
    obj = getattr(cl, name)
    if inspect.isclass(obj):
        try:
            sig = str(inspect.signature(obj))
        except (TypeError, ValueError):
            sig = ""
        lines = [f"### `{name}{sig}`", "", _summary(obj)]
        methods = [m for m, f in vars(obj).items() if not m.startswith("_")
                   and (inspect.isfunction(f) or isinstance(f, (classmethod, staticmethod,
                                                                 property)))]
        for m in methods:
            member = getattr(obj, m)
            text = _summary(member)
            lines.append(f"- `{m}`" + (f": {text}" if text else ""))
        return "\n".join(lines)
    if callable(obj):
        return f"### `{name}{inspect.signature(obj)}`\n\n{_summary(obj)}"
    return f"### `{name}`\n\n`{obj!r}`"


def render() -> str:
    listed = [n for _, names in GROUPS for n in names]
    missing = sorted(set(cl.__all__) - set(listed) - {"__version__"})
    if missing:
        raise SystemExit(f"make_api.py: group these public names: {', '.join(missing)}")
    out = ["# The Python API", "",
           "Generated from the docstrings by `python docs/make_api.py` (a test checks it is "
           f"current). `import creepture_lab as cl`; version {cl.__version__}.", "",
           _summary(cl), ""]
    for title, names in GROUPS:
        out += [f"## {title}", ""]
        for name in names:
            out += [_entry(name), ""]
    out += ["## Renamed", "", "Old names work for one more release, with a DeprecationWarning:",
            ""]
    out += [f"- `{old}`: now `{new}`." for old, new in cl._DEPRECATED.items()]
    out += ["- `Evolution.ga`: now `Evolution.search` (the run's search: the GA or "
            "MAP-Elites).", ""]
    return "\n".join(out).rstrip() + "\n"


if __name__ == "__main__":
    text = render()
    if "--check" in sys.argv:
        sys.exit(0 if PAGE.exists() and PAGE.read_text() == text else 1)
    PAGE.write_text(text)
    print(f"wrote {PAGE}")
