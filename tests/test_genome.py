import numpy as np
import pytest

from creepture_lab.errors import GenomeError
from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome, SavedGenome


def _saved(segments=2, seed=0):
    g = Genome.random(segments, np.random.default_rng(seed))
    cfg = LabConfig().with_value("body.segments", segments)
    return g, cfg, g.to_yaml(cfg, {"fitness": 1.5, "distance": 2.0, "energy": 50.0,
                                   "generation": 3, "seed": seed})


def test_random_genome_shapes_and_ranges():
    g = Genome.random(3, np.random.default_rng(1))
    assert g.weights.shape == (6, 6) and g.initial_state.shape == (6, 4)
    assert set(np.unique(g.weights)) <= {-1, 0, 1}
    assert np.all(np.abs(g.initial_state) <= 1)


def test_file_round_trip_is_bit_exact():
    g, cfg, text = _saved(3, seed=7)
    saved = SavedGenome.from_yaml(text)
    assert saved.genome == g
    assert np.array_equal(saved.genome.initial_state, g.initial_state)  # full precision
    assert saved.config == cfg
    assert saved.result == {"fitness": 1.5, "distance": 2.0, "energy": 50.0, "generation": 3,
                            "seed": 7}
    assert text.startswith("format: creepture-genome/2\n")
    assert Genome.from_yaml(text) == g
    assert not saved.legacy


def test_a_version_0_1_file_keeps_its_genome_but_not_its_old_body_config():
    g, _, text = _saved(2, seed=3)
    old = text.replace("format: creepture-genome/2", "format: creepture-genome/1").replace(
        "  engine: pymunk\n", "  gravity: -9.8\n  step: 0.016666666666666666\n")
    saved = SavedGenome.from_yaml(old)
    assert saved.legacy and saved.genome == g and saved.result == {}
    assert saved.config == LabConfig().with_value("body.segments", 2)


def _mutate(text, old, new):
    assert old in text
    return text.replace(old, new, 1)


@pytest.mark.parametrize("edit, fragment", [
    (lambda t: _mutate(t, "format: creepture-genome/2", "format: other/9"), "not a genome file"),
    (lambda t: _mutate(t, "segments: 2\n", "segments: 3\n"), "weights must be a list of 6 rows"),
    (lambda t: _mutate(t, "segments: 2\n", "segments: 1000000\n"), "segments must be an integer in [1, 64]"),
    (lambda t: _mutate(t, "segments: 2\n", "segments: two\n"), "segments must be an integer"),
    (lambda t: t.replace("weights:\n- [", "weights:\n- [7, ", 1), "row 0 must be a list of 4"),
    (lambda t: _weights_cell(t, "2"), "must be -1, 0 or 1"),
    (lambda t: _weights_cell(t, "0.5"), "must be an integer"),
    (lambda t: _state_cell(t, ".nan"), "must be finite"),
    (lambda t: _state_cell(t, "1.5"), "must be in [-1, 1]"),
    (lambda t: _state_cell(t, "abc"), "must be a number"),
    (lambda t: t + "extra: 1\n", "unknown key in genome file: extra"),
    (lambda t: _mutate(t, "tau: 0.6", "tau: -1"), "genome file's config: cpg.tau must be in"),
    (lambda t: _mutate(t, "fitness: 1.5", "fitness: high"), "result.fitness must be a number"),
    (lambda t: "[1, 2", "not valid YAML"),
    (lambda t: "- just\n- a list\n", "must be a mapping"),
    (lambda t: "a: &x [1]\nb: *x\n", "aliases"),
    (lambda t: "a: " + "[" * 40 + "]" * 40, "nested deeper"),
])
def test_malformed_genome_files_raise_clear_errors(edit, fragment):
    _, _, text = _saved()
    with pytest.raises(GenomeError) as err:
        SavedGenome.from_yaml(edit(text))
    assert fragment in str(err.value), str(err.value)


def _weights_cell(text, value):
    head, _, rest = text.partition("weights:\n- [")
    return head + "weights:\n- [" + value + rest[rest.index(","):]


def _state_cell(text, value):
    head, _, rest = text.partition("initial_state:\n- [")
    return head + "initial_state:\n- [" + value + rest[rest.index(","):]


def test_binary_garbage_is_refused():
    with pytest.raises(GenomeError, match="not UTF-8"):
        SavedGenome.from_yaml(bytes(range(256)))
    with pytest.raises(GenomeError, match="NUL"):
        SavedGenome.from_yaml(b"format: \x00")


def test_genome_arrays_validated():
    with pytest.raises(GenomeError, match="num x num"):
        Genome(np.zeros((3, 3), int), np.zeros((3, 4)))
    with pytest.raises(GenomeError, match="initial_state must be 4 x 4"):
        Genome(np.zeros((4, 4), int), np.zeros((4, 3)))
    with pytest.raises(GenomeError, match="-1, 0, 1"):
        Genome(np.full((4, 4), 2), np.zeros((4, 4)))
