import dataclasses
import math
from importlib import resources

import pytest
import yaml
from conftest import ROOT

from creepture_lab.errors import ConfigError
from creepture_lab.model.config import PRESETS, LabConfig, field_info, load_config


def test_defaults_are_the_papers_tables():
    c = LabConfig()
    assert (c.cpg.tau, c.cpg.tau_prime, c.cpg.beta, c.cpg.w0, c.cpg.ue, c.cpg.m1, c.cpg.m2) == \
        (0.6, 0.6, 5.5, 2.0, 1.0, 700.0, 700.0)
    assert (c.ga.population, c.ga.generations, c.ga.elites, c.ga.crossover_rate,
            c.ga.mutation_rate, c.ga.mutation_range) == (100, 150, 30, 0.7, 0.05, 0.01)
    assert c.ga.crossover == "npoint"
    assert (c.body.radius, c.body.beam_width, c.body.joint_offset, c.body.joint_limit,
            c.body.motor_torque, c.world.gravity, c.world.step) == (2.0, 4.0, 1.0, 90.0, 500.0,
                                                                    -9.8, 1 / 60)
    assert (c.world.iterations, c.world.position_iterations) == (8, 3)  # Box2D's, as the original
    assert c.body.engine == "pymunk" and c.body.first_beam_friction == 1.0
    assert (c.fitness.seconds, c.fitness.gamma) == (20.0, 0.01)
    assert c.fitness_ticks == 1200 and c.num == 8


def test_yaml_round_trip_is_exact():
    c = LabConfig().with_overrides({"cpg.tau": 0.1 + 0.2, "body.segments": 3,
                                    "fitness.distance": "com"})
    assert LabConfig.from_yaml(c.to_yaml()) == c


def test_shipped_example_config_is_the_defaults_and_annotated():
    text = resources.files("creepture_lab").joinpath("example_config.yaml").read_text()
    assert LabConfig.from_yaml(text) == LabConfig()
    data = yaml.safe_load(text)
    for section in dataclasses.fields(LabConfig):
        keys = [f.name for f in dataclasses.fields(getattr(LabConfig(), section.name))]
        assert list(data[section.name]) == keys  # every key, in the dataclass's order
    for line in text.splitlines():
        if line.startswith("  ") and not line.lstrip().startswith("#"):
            assert "#" in line, line  # and explained


def test_partial_config_keeps_other_defaults():
    c = LabConfig.from_yaml("ga:\n  population: 40\nbody: {segments: 2}\n")
    assert c.ga.population == 40 and c.body.segments == 2 and c.cpg == LabConfig().cpg


@pytest.mark.parametrize("text, fragment", [
    ("cpg: {tauu: 1}", "unknown key cpg.tauu"),
    ("gaa: {}", "unknown section 'gaa'"),
    ("cpg: {tau: fast}", "cpg.tau must be a number"),
    ("cpg: {tau: true}", "cpg.tau must be a number"),
    ("ga: {population: 10.5}", "ga.population must be an integer"),
    ("cpg: {beta: .nan}", "cpg.beta must be a finite number"),
    ("cpg: {beta: .inf}", "cpg.beta must be a finite number"),
    ("ga: {crossover_rate: 1.5}", "ga.crossover_rate must be in [0, 1]"),
    ("ga: {mutation_rate: -0.1}", "ga.mutation_rate must be in [0, 1]"),
    ("ga: {population: 10, elites: 10}", "ga.elites must be in [1, population - 1 = 9]"),
    ("ga: {population: 1000000000}", "ga.population must be in [2, 10000]"),
    ("body: {segments: 0}", "body.segments must be in [1, 64]"),
    ("body: {segments: 1000000}", "body.segments must be in [1, 64]"),
    ("world: {step: 0}", "world.step must be in (0, 0.1]"),
    ("world: {step: -0.01}", "world.step must be in (0, 0.1]"),
    ("body: {step: 0.01}", "unknown key body.step"),
    ("body: {engine: ode}", "body.engine must be one of pymunk, box2d"),
    ("ga: {crossover: twopoint}", "ga.crossover must be one of npoint, uniform, original"),
    ("ga: {mutation: gauss}", "ga.mutation must be one of paper, original"),
    ("ga: {state_grid: 0.6}", "ga.state_grid must be in [0, 0.5]"),
    ("fitness: {distance: tail}", "fitness.distance must be one of head, com"),
    ("cpg: [1, 2]", "section cpg must be a mapping"),
    ("- 1\n- 2\n", "a config must be a mapping"),
    ("cpg: {tau: 0.01}", "cpg.tau and cpg.tau_prime must be at least 2 * world.step"),
    ("cpg: {tau: [", "config is not valid YAML at line 1"),
    ("a: &x [1]\nb: *x\n", "aliases"),
    ("x: " + "[" * 50 + "]" * 50, "nested deeper than"),
])
def test_bad_configs_raise_one_clear_error(text, fragment):
    with pytest.raises(ConfigError) as err:
        LabConfig.from_yaml(text)
    assert fragment in str(err.value)
    assert "\n" not in str(err.value)


def test_non_yaml_bytes_are_refused():
    with pytest.raises(ConfigError, match="not UTF-8"):
        LabConfig.from_yaml(b"\xff\xfe\x00garbage")
    with pytest.raises(ConfigError, match="larger than"):
        LabConfig.from_yaml(b"#" * (5 * 1024 * 1024))


def test_with_value_validates_and_field_info_describes():
    c = LabConfig()
    assert c.with_value("cpg.beta", 3).cpg.beta == 3.0
    with pytest.raises(ConfigError, match="unknown key cpg.nope"):
        c.with_value("cpg.nope", 1)
    with pytest.raises(ConfigError, match="ga.mutation_rate"):
        c.with_value("ga.mutation_rate", math.nan)
    info = field_info("body.segments")
    assert info["reset"] is True and info["lo"] == 1 and info["default"] == 4
    assert field_info("cpg.tau")["reset"] is False


def test_presets_load_by_name_and_differ_as_model_md_says():
    paper, original, main, lab = (load_config(name) for name in PRESETS)
    assert paper == LabConfig() == load_config(None)
    assert (original.cpg.m1, original.cpg.m2, original.body.first_beam_friction) == \
        (720.0, 720.0, 0.2)
    assert (original.ga.crossover, original.ga.mutation, original.ga.mutation_rate,
            original.ga.mutation_range, original.ga.state_grid) == \
        ("original", "original", 0.01, 0.01, 0.001)
    assert main.ga.elites == 70 and main.fitness_ticks == 1900
    assert main.with_overrides({"ga.elites": 30, "fitness.seconds": 20.0}) == original
    assert lab == paper.with_overrides({"genome.encoding": "wave", "genome.switch_after": 30,
                                        "genome.wave_states": "alternate"})


def test_serve_with_no_config_runs_the_lab_preset_and_with_one_that_config(monkeypatch):
    from creepture_lab.cli.main import main

    seen = []
    monkeypatch.setattr("creepture_lab.lab.server.serve",
                        lambda config, **kw: seen.append((config, kw["adopt"])) or 0)
    assert main(["serve", "--port", "0"]) == 0
    assert main(["serve", "--port", "0", "--config", "paper"]) == 0
    assert seen == [(load_config("lab"), True), (LabConfig(), False)]


def test_a_config_path_still_works_and_unknown_names_are_one_line(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text("body: {segments: 3}\n")
    assert load_config(str(path)).body.segments == 3
    with pytest.raises(ConfigError, match="no config file or preset named 'papr'"):
        load_config("papr")
    with pytest.raises(ConfigError, match="cannot read config"):
        load_config(str(tmp_path / "missing.yaml"))


def test_libyaml_reads_what_the_python_loader_reads_and_refers_the_rest(monkeypatch):
    from creepture_lab.model import yamlio

    if yamlio._CLoader is None:
        pytest.skip("PyYAML without libyaml: the pure-Python loader reads everything")
    texts = [p.read_text() for p in sorted((ROOT / "docs" / "results").rglob("best.yaml"))[:40]]
    texts += [(ROOT / "creepture_lab" / "example_config.yaml").read_text(),
              "a: 1.0000000000000002\nb: [.inf, -0.0, 1e-320, 0x1f, yes, ~, '2026-12-25']\n"]
    fast = [yamlio.load_yaml(t) for t in texts]
    with monkeypatch.context() as m:
        m.setattr(yamlio, "_CLoader", None)
        assert [yamlio.load_yaml(t) for t in texts] == fast  # the same values, bit for bit
    # A well-formed document never reaches the pure-Python loader; the rest all do, so
    # every error message is that loader's.
    monkeypatch.setattr(yamlio, "_LimitedLoader", None)
    assert yamlio.load_yaml(texts[-1])["a"] == 1.0000000000000002
    for bad in ("a: &x [1]\nb: *x\n", "x: " + "[" * 50 + "]" * 50, "cpg: {tau: [",
                "a: 1\n---\nb: 2\n", "a: \x07\n"):
        with pytest.raises(TypeError):  # the None loader called
            yamlio.load_yaml(bad)
