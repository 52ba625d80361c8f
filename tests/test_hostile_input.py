"""Property-based: mutated configs and genomes never produce anything but a clear error."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import main_cli
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from creepture_lab.errors import CreeptureError
from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome, SavedGenome

GENOME_TEXT = Genome.random(2, np.random.default_rng(0)).to_yaml(
    LabConfig().with_value("body.segments", 2), {"fitness": 1.0, "distance": 2.0})
CONFIG_TEXT = LabConfig().to_yaml()

NASTY = st.sampled_from([
    "", " ", "\n", "- ", ": ", "{", "}", "[", "]", "&a", "*a", "!!python/object:os.system",
    ".nan", "-.inf", "1e999", "-1", "0", "99999999999999999999", "true", "null", "~", "'x'",
    "\t", "#", "\x00", "\ufeff", "%YAML 1.1", "---", "...", "<<: *a", "? ", "|", ">",
])


@st.composite
def mutated(draw, text: str) -> str:
    """Replace, insert or delete a few spans of ``text``."""
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(text)))
        j = min(len(text), i + draw(st.integers(0, 12)))
        piece = draw(st.one_of(NASTY, st.text(max_size=8)))
        text = text[:i] + piece + text[j:]
    return text


def loads_or_clear_error(load, text: str) -> None:
    try:
        load(text)
    except CreeptureError as exc:
        message = str(exc)
        assert message and "\n" not in message and "Traceback" not in message


def test_a_key_with_a_line_break_is_named_on_one_line():
    # found by the test below in CI: YAML folds "f<newline><newline> shared" into one key
    with pytest.raises(CreeptureError) as error:
        LabConfig.from_yaml("cpg: {tau: 0.6, f\n\n shared, feedback_tau: 0.1}\n")
    assert str(error.value).startswith("unknown key cpg.f\\nshared (known: tau, ")


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated(CONFIG_TEXT))
def test_mutated_configs_load_or_fail_clearly(text):
    loads_or_clear_error(LabConfig.from_yaml, text)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated(GENOME_TEXT))
def test_mutated_genomes_load_or_fail_clearly(text):
    loads_or_clear_error(SavedGenome.from_yaml, text)


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=2000))
def test_arbitrary_bytes_load_or_fail_clearly(data):
    loads_or_clear_error(LabConfig.from_yaml, data)
    loads_or_clear_error(SavedGenome.from_yaml, data)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(mutated(GENOME_TEXT))
def test_the_cli_never_shows_a_traceback(tmp_path_factory, text):
    path = tmp_path_factory.mktemp("h") / "g.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    # in this process: an exception main() does not turn into a one-line error escapes and
    # fails the test, as a traceback would fail a user (test_engine_cli runs real processes)
    proc = main_cli("replay", path, "--seconds", "1", "--json")
    assert proc.returncode in (0, 2), proc.stderr
    assert "Traceback" not in proc.stderr
    if proc.returncode == 2:
        assert proc.stderr.startswith("error: ") and proc.stderr.count("\n") == 1
