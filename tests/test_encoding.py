"""genome.encoding: wave (model/encoding.py): a 2-segment genome copied along the body, its
file, and replaying it on another number of segments."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import main_cli, run_cli

from creepture_lab.errors import ConfigError, GenomeError
from creepture_lab.model import encoding
from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome, load_genome

# A hand-written 2-segment genome: blocks named as in model/encoding.py's docstring.
W2 = np.array([[1, -1, 0, 1],     # rows 0-1: segment 0; [0:2, 0:2] tail's own block T,
               [0, 1, -1, 0],     # [0:2, 2:4] input from the next segment N
               [1, 1, -1, 0],     # rows 2-3: [2:4, 0:2] input from the previous one P,
               [-1, 0, 1, 1]])    # [2:4, 2:4] every other segment's own block B
A = np.array([[0.5, -0.5, 0.25, 0.0], [1.0, 0.0, -1.0, 0.5]])   # segment 0's states
B = np.array([[-0.5, 0.5, 0.75, 1.0], [0.0, 0.0, 1.0, -0.5]])   # the last segment's
GENES = Genome(W2, np.concatenate([A, B]))


def test_a_hand_written_genome_expands_to_the_documented_three_segment_genome():
    T, N, P, Bk, Z = W2[0:2, 0:2], W2[0:2, 2:4], W2[2:4, 0:2], W2[2:4, 2:4], np.zeros((2, 2))
    expected = np.block([[T, N, Z],
                         [P, Bk, N],
                         [Z, P, Bk]])
    grown = encoding.grow(GENES, 3, "linear")
    assert np.array_equal(grown.weights, expected)
    assert np.array_equal(grown.initial_state, np.concatenate([A, (A + B) / 2, B]))


def test_alternate_states_give_each_segment_the_first_or_the_second_segment_s_states():
    grown = encoding.grow(GENES, 5, "alternate")
    assert np.array_equal(grown.weights, encoding.grow(GENES, 5).weights)  # the same blocks
    assert np.array_equal(grown.initial_state, np.concatenate([A, B, A, B, A]))
    assert encoding.grow(GENES, 2, "alternate") == GENES
    assert encoding.genes(grown, "alternate") == GENES
    with pytest.raises(GenomeError, match="not a wave genome with linear states"):
        encoding.genes(grown, "linear")  # its middle segment is not (A + B) / 2


def test_an_alternate_wave_run_replays_grown_under_its_own_rule(tmp_path):
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 1.0}\ngenome: {encoding: wave, wave_states: "
                      "alternate}\n")
    out = tmp_path / "run"
    done = main_cli("evolve", "--config", config, "--segments", "3", "--population", "6",
                    "--elites", "2", "--generations", "1", "--workers", "1", "--out", out)
    assert done.returncode == 0, done.stderr
    saved = load_genome(out / "best.yaml")
    genes = encoding.genes(saved.genome, "alternate")
    proc = run_cli("replay", out, "--segments", "6", "--seconds", "1", "--json")
    assert proc.returncode == 0, proc.stderr
    from creepture_lab import simulate

    expected = simulate([encoding.grow(genes, 6, "alternate")],
                        saved.config.with_value("body.segments", 6), [1.0])[0]
    assert json.loads(proc.stdout)["fitness"] == expected.fitness
    linear = run_cli("replay", out, "--segments", "6", "--wave-states", "linear",
                     "--seconds", "1", "--json")
    assert linear.returncode == 0, linear.stderr
    expected = simulate([encoding.grow(genes, 6, "linear")],
                        saved.config.with_value("body.segments", 6), [1.0])[0]
    assert json.loads(linear.stdout)["fitness"] == expected.fitness
    alone = main_cli("replay", out, "--wave-states", "linear")
    assert alone.returncode != 0 and "give --segments N with it" in alone.stderr


def test_at_two_segments_it_is_the_identity_and_the_genes_come_back_from_any_length():
    assert encoding.grow(GENES, 2) == GENES
    for segments in (1, 3, 5, 8):
        grown = encoding.grow(GENES, segments)
        assert grown.segments == segments
        if segments > 1:
            assert encoding.genes(grown) == GENES
            assert encoding.grow(grown, 4) == encoding.grow(GENES, 4)


def test_a_direct_genome_of_more_than_two_segments_does_not_grow():
    genome = Genome.random(3, np.random.default_rng(1))
    with pytest.raises(GenomeError, match="not a wave genome"):
        encoding.grow(genome, 8)


def test_bad_values_get_one_line():
    with pytest.raises(ConfigError, match="genome.encoding must be one of direct, wave"):
        LabConfig.from_dict({"genome": {"encoding": "indirect"}})
    with pytest.raises(ConfigError, match="genome.wave_states must be one of linear, "
                                          "alternate"):
        LabConfig.from_dict({"genome": {"wave_states": "sine"}})
    with pytest.raises(ConfigError, match="unknown key genome.size"):
        LabConfig.from_dict({"genome": {"size": 3}})
    with pytest.raises(ConfigError, match="map-elites archive keeps whole genomes"):
        LabConfig.from_dict({"genome": {"encoding": "wave"},
                             "search": {"algorithm": "map-elites"}})


def test_a_config_without_the_section_is_direct():
    assert LabConfig.from_dict({"ga": {"seed": 1}}).genome.encoding == "direct"


def test_states_alternate_by_default_but_a_file_written_before_the_key_grows_linearly():
    assert LabConfig.from_dict({"genome": {"encoding": "wave"}}).genome.wave_states == \
        "alternate"
    assert encoding.grow(GENES, 3) == encoding.grow(GENES, 3, "alternate")
    written = LabConfig().to_dict()  # what a run or genome file holds, every key
    del written["genome"]["wave_states"]
    assert LabConfig.from_dict(written).genome.wave_states == "linear"
    del written["genome"]  # a file from before genome.encoding too
    assert LabConfig.from_dict(written).genome.wave_states == "linear"


def test_a_wave_run_records_its_encoding_and_replays_on_eight_segments(tmp_path):
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 2.0}\n")
    out = tmp_path / "run"
    done = main_cli("evolve", "--config", config, "--encoding", "wave", "--segments", "4",
                    "--population", "8", "--elites", "2", "--generations", "2",
                    "--workers", "1", "--out", out)
    assert done.returncode == 0, done.stderr
    saved = load_genome(out / "best.yaml")
    assert saved.config.genome.encoding == "wave" and saved.genome.segments == 4
    genes = encoding.genes(saved.genome)  # the file's genome is its genes grown to 4
    proc = run_cli("replay", out, "--segments", "8", "--seconds", "2", "--json")
    assert proc.returncode == 0, proc.stderr
    replayed = json.loads(proc.stdout)
    from creepture_lab import simulate

    on_eight = saved.config.with_value("body.segments", 8)
    expected = simulate([encoding.grow(genes, 8)], on_eight, [2.0])[0]
    assert replayed["distance"]["2"] == expected.distances[2.0]
    assert replayed["fitness"] == expected.fitness


def test_replaying_a_direct_genome_on_another_length_is_one_line(tmp_path):
    path = tmp_path / "g.yaml"
    config = LabConfig().with_value("body.segments", 3)
    path.write_text(Genome.random(3, np.random.default_rng(2)).to_yaml(config))
    proc = main_cli("replay", path, "--segments", "6")
    assert proc.returncode != 0 and "not a wave genome" in proc.stderr
    assert proc.stderr.strip().count("\n") == 0, proc.stderr


def test_at_two_segments_a_wave_run_is_the_direct_run():
    from creepture_lab.search.interface import make_search

    base = LabConfig().with_overrides({"body.segments": 2, "ga.population": 10,
                                       "ga.elites": 3, "ga.seed": 5})
    direct, wave = (make_search(base.with_value("genome.encoding", e)) for e in
                    ("direct", "wave"))
    rng = np.random.default_rng(0)
    for _ in range(4):
        asked = direct.ask()
        assert wave.ask() == asked
        fitness = rng.normal(size=len(asked))
        direct.tell(fitness)
        wave.tell(fitness)
    assert wave.best.genome == direct.best.genome
    assert np.array_equal(wave.weights, direct.weights)


def test_a_run_starts_from_a_grown_two_segment_genome(tmp_path):
    path = tmp_path / "two.yaml"
    path.write_text(GENES.to_yaml(LabConfig().with_value("body.segments", 2)))
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 2.0}\n")
    for algorithm in ("ga", "cma-es"):
        out = tmp_path / algorithm
        done = main_cli("evolve", "--config", config, "--algorithm", algorithm, "--from", path,
                        "--segments", "5", "--population", "6", "--elites", "2",
                        "--generations", "1", "--workers", "1", "--out", out)
        assert done.returncode == 0, done.stderr
        start = load_genome(out / "start.yaml").genome
        assert start == encoding.grow(GENES, 5)
        best = load_genome(out / "best.yaml").genome
        if algorithm == "ga":  # the first generation holds it
            from creepture_lab import simulate

            own = simulate([start], load_genome(out / "best.yaml").config)[0].fitness
            assert load_genome(out / "best.yaml").result["fitness"] >= own
        else:  # CMA-ES samples around it: ternary weights near the start's
            assert (best.weights != start.weights).mean() < 0.5
    proc = main_cli("evolve", "--resume", tmp_path / "ga", "--from", path)
    assert proc.returncode != 0 and "--resume continues a run" in proc.stderr


def test_a_start_genome_grows_by_the_rule_asked_or_else_by_its_own(tmp_path):
    two = tmp_path / "two.yaml"
    two.write_text(GENES.to_yaml(LabConfig().with_value("body.segments", 2)))
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 1.0}\n")
    alternate = LabConfig().with_overrides({"body.segments": 3,
                                            "genome.wave_states": "alternate"})
    three = tmp_path / "three.yaml"  # a 3-segment wave genome made with alternate states
    three.write_text(encoding.grow(GENES, 3, "alternate").to_yaml(alternate))
    cases = [(two, ["--wave-states", "alternate"], encoding.grow(GENES, 5, "alternate")),
             (three, [], encoding.grow(GENES, 5, "alternate")),
             (three, ["--wave-states", "linear"], encoding.grow(GENES, 5, "linear"))]
    for i, (path, flags, expected) in enumerate(cases):
        out = tmp_path / f"run-{i}"
        done = main_cli("evolve", "--config", config, "--from", path, *flags, "--segments",
                        "5", "--population", "4", "--elites", "1", "--generations", "1",
                        "--workers", "1", "--out", out)
        assert done.returncode == 0, done.stderr
        assert load_genome(out / "start.yaml").genome == expected, (path.name, flags)
