"""Live tuning you can trust, in headless Chromium, typing as a person types (one key at a
time): a typed value is applied whole or not at all, every change is on the record (the
run's changes.jsonl, a mark on the fitness chart, the Runs tab's list), and a change that
lowers fitness loses no best genome. One small lab for the module (2 segments, population
24, a 3 s window); assertions go through the run directory and the engine."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from conftest import free_port, wait_until
from test_lab_browser import (
    ARTIFACTS,
    TEST_FPS,
    VIEWPORT,
    input_for,
    lab_page,
    number_box,
    tab,
)

from creepture_lab import LabConfig, load_genome, read_changes, read_history, simulate
from creepture_lab.runs.changes import stretch_file

pytestmark = pytest.mark.browser
playwright_api = pytest.importorskip("playwright.sync_api")

CONFIG = LabConfig().with_overrides({"body.segments": 2, "ga.generations": 2000,
                                     "ga.population": 24, "ga.elites": 6,
                                     "fitness.seconds": 3.0})
KEY_DELAY = 120  # ms between keys: a person typing


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    from creepture_lab.lab.server import LabServer

    server = LabServer(CONFIG, host="127.0.0.1", port=free_port(),
                       out=tmp_path_factory.mktemp("tuning"), workers=2, fps=TEST_FPS)
    yield server
    server.close()


@pytest.fixture(scope="module")
def page(lab, tmp_path_factory):
    with lab_page(lab, tmp_path_factory.mktemp("profile"), CONFIG.ga.generations) as page:
        yield page


def run_dir(lab) -> Path:
    return Path(lab.engine.status.run)


def config_yaml(lab) -> LabConfig:
    return LabConfig.from_yaml((run_dir(lab) / "config.yaml").read_text())


def type_into(page, label, text: str, then: str = "Enter"):
    """Select the box's text and type over it key by key, then Enter (or Tab: leave it)."""
    box = number_box(page, label)
    box.click()
    box.press("Control+a")
    page.keyboard.type(text, delay=KEY_DELAY)
    page.keyboard.press(then)
    return box


def generations(lab) -> int:
    return lab.engine.status.generation


def test_a_typed_value_is_applied_whole(page, lab):
    tab(page, "Settings")
    box = type_into(page, "tau", "0.9")
    wait_until(lambda: config_yaml(lab).cpg.tau == 0.9, 30, what="config.yaml to say 0.9")
    assert lab.engine.config.cpg.tau == 0.9
    assert [v for _, k, v in lab.engine.received if k == "cpg.tau"] == [0.9]  # no 0, no 0.98
    wait_until(lambda: box.input_value() == "0.9", 10, what="the box to show 0.9")
    # leaving the box applies too
    type_into(page, "tau", "0.75", then="Tab")
    wait_until(lambda: lab.engine.config.cpg.tau == 0.75, 30, what="tau 0.75")
    wait_until(lambda: [c.new for c in read_changes(run_dir(lab)) if c.key == "cpg.tau"]
               == [0.9, 0.75], 30, what="changes.jsonl to hold 0.9, then 0.75")


def test_a_value_typed_fast_or_pasted_is_applied_whole(page, lab):
    # viser sends a control's messages at most every 50 ms and keeps only the latest, so an
    # Enter right after the last key could send the submit in place of the value waiting
    tab(page, "Settings")
    for value in ("0.85", "1.35", "0.65"):
        box = number_box(page, "tau")
        box.click()
        box.press("Control+a")
        page.keyboard.type(value)  # no pause between keys, then Enter at once
        page.keyboard.press("Enter")
        wait_until(lambda: lab.engine.config.cpg.tau == float(value), 30,
                   what=f"tau {value}, as typed")
    assert [v for _, k, v in lab.engine.received if k == "cpg.tau"][-3:] == [0.85, 1.35, 0.65]
    box = number_box(page, "tau")
    box.click()
    box.press("Control+a")
    page.keyboard.insert_text("0.95")  # pasted
    page.keyboard.press("Enter")
    wait_until(lambda: lab.engine.config.cpg.tau == 0.95, 30, what="tau 0.95, as pasted")


# On a loaded CI page, of "0.1" typed into a box only the "0" reached the server, and the
# submit applied 0.0: keystrokes can be lost in viser's throttle. This drops every keystroke
# on its way out (viser's path to its websocket worker), so what reaches the server is what
# the page sends with the submit.
DROP_KEYSTROKES = """() => {
    const inner = Worker.prototype.postMessage;
    window.__dropping = true;
    Worker.prototype.postMessage = function (data, ...rest) {
        if (window.__dropping && data && data.type === "send"
                && data.message.type === "GuiUpdateMessage") return;
        return inner.call(this, data, ...rest);
    };
}"""


def test_a_value_whose_keystrokes_never_reached_the_server_is_applied_as_the_box_shows(
        page, lab):
    tab(page, "Settings")
    page.evaluate(DROP_KEYSTROKES)
    try:
        type_into(page, "crossover rate", "0.35")  # a slider's box, then Enter
        wait_until(lambda: lab.engine.config.ga.crossover_rate == 0.35, 30,
                   what="crossover rate 0.35, as the box shows")
        type_into(page, "crossover points", "4", then="Tab")  # a number box, then leaving
        wait_until(lambda: lab.engine.config.ga.points == 4, 30,
                   what="4 crossover points, as the box shows")
    finally:
        page.evaluate("() => { window.__dropping = false; }")
    assert [v for _, k, v in lab.engine.received if k == "ga.crossover_rate"] == [0.35]
    assert [v for _, k, v in lab.engine.received if k == "ga.points"] == [4]
    assert config_yaml(lab).ga.crossover_rate == 0.35
    assert config_yaml(lab).ga.points == 4


def test_a_box_being_typed_in_keeps_its_draft_when_another_setting_changes(page, lab):
    tab(page, "Settings")
    box = number_box(page, "crossover points")
    box.click()
    box.press("Control+a")
    page.keyboard.type("3", delay=KEY_DELAY)  # not committed yet
    wait_until(lambda: lab.lab.settings.handles["ga.points"].value == "3", 30,
               what="the draft on the server")
    lab.engine.propose("cpg.tau_prime", 1.2)  # a change from elsewhere (the API, a tab)
    wait_until(lambda: number_box(page, "tau'").input_value() == "1.2", 30,
               what="the page to show the other change")
    assert box.input_value() == "3"  # the draft was left alone
    page.keyboard.press("Enter")
    wait_until(lambda: lab.engine.config.ga.points == 3, 30, what="3 crossover points")
    assert [v for _, k, v in lab.engine.received if k == "ga.points"][-1:] == [3]


def test_an_out_of_range_value_is_refused_and_changes_nothing(page, lab):
    tab(page, "Settings")
    before = lab.engine.config.cpg.tau
    for then in ("Enter", "Tab"):  # Tab: the box's own clamp to 5 must not be sent either
        box = type_into(page, "tau", "50", then=then)
        page.get_by_text(re.compile(r"tau must be in \[0.05, 5\]; got 50")).first.wait_for(
            timeout=20_000)
        wait_until(lambda: box.input_value() == f"{before:g}", 20, what="the box to revert")
    assert lab.engine.config.cpg.tau == before == config_yaml(lab).cpg.tau
    assert 50.0 not in [v for _, k, v in lab.engine.received if k == "cpg.tau"]
    assert 5.0 not in [v for _, k, v in lab.engine.received if k == "cpg.tau"]
    assert all(c.new != 5.0 for c in read_changes(run_dir(lab)))
    page.screenshot(path=ARTIFACTS / "tuning-refused.png")


def test_a_value_that_is_not_a_number_is_refused_with_the_old_value_shown(page, lab):
    tab(page, "Settings")
    box = type_into(page, "population", "abc")
    page.get_by_text("population must be a number; got 'abc'").first.wait_for(timeout=20_000)
    wait_until(lambda: box.input_value() == "24", 20, what="the box to show 24 again")
    box = number_box(page, "crossover rate")  # a slider's box emptied: no number either
    before = lab.engine.config.ga.crossover_rate
    box.click()
    box.press("Control+a")
    box.press("Backspace")
    page.keyboard.press("Enter")
    page.get_by_text(f"crossover rate must be a number; crossover rate stays {before:g}").first.wait_for(
        timeout=20_000)
    thumb = input_for(page, "crossover rate").locator("[role=slider]").first
    assert float(thumb.get_attribute("aria-valuenow")) == before  # the slider stays there
    wait_until(lambda: box.input_value() == f"{before:g}", 20, what="its box to show it again")
    box = number_box(page, "tau")  # and another slider's box emptied, left by Tab
    box.click()
    box.press("Control+a")
    box.press("Backspace")
    page.keyboard.press("Tab")
    page.get_by_text(f"tau must be a number; tau stays {lab.engine.config.cpg.tau:g}"
                     ).first.wait_for(timeout=20_000)
    wait_until(lambda: box.input_value() == f"{lab.engine.config.cpg.tau:g}", 20,
               what="tau's box to show it again")
    page.screenshot(path=ARTIFACTS / "tuning-refilled.png")
    assert lab.engine.config.ga.crossover_rate == before
    assert lab.engine.config.ga.population == 24 == config_yaml(lab).ga.population
    # and a number too big for the run, typed key by key: refused whole, not half applied
    box = type_into(page, "elites", "500")
    page.get_by_text(re.compile(r"elites must be in \[1, 1999\]; got 500|elites .* population"
                                )).first.wait_for(timeout=20_000)
    wait_until(lambda: box.input_value() == "6", 20, what="elites back to 6")
    assert lab.engine.config.ga.elites == 6 == config_yaml(lab).ga.elites


def test_a_dragged_slider_is_applied_once_when_released(page, lab):
    tab(page, "Settings")
    def sent():
        return [v for _, k, v in lab.engine.received if k == "ga.mutation_range"]

    slider = input_for(page, "mutation range")
    track, thumb = slider.bounding_box(), slider.locator("[role=slider]").first.bounding_box()
    x, y = thumb["x"] + thumb["width"] / 2, thumb["y"] + thumb["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, 7):  # a drag through several values, each sent to the server
        page.mouse.move(x + k * track["width"] * 0.05, y, steps=3)
    page.mouse.up()
    value = wait_until(lambda: sent()[-1] if sent() else None, 30, what="the release")
    assert len(sent()) == 1 and value > 0.01  # one value: where it was let go
    wait_until(lambda: config_yaml(lab).ga.mutation_range == value, 30, what="config.yaml")


def test_a_change_mid_run_is_in_the_change_log_and_marked_on_the_chart(page, lab):
    tab(page, "Run")
    page.get_by_role("button", name="Start", exact=True).click()
    wait_until(lambda: generations(lab) >= 3, 120, what="3 generations")
    tab(page, "Settings")
    type_into(page, "mutation rate", "0.1")
    change = wait_until(lambda: next((c for c in read_changes(run_dir(lab))
                                      if c.key == "ga.mutation_rate"), None), 30,
                        what="the change in changes.jsonl")
    assert (change.old, change.new, change.source) == (0.05, 0.1, "lab")
    wait_until(lambda: len(read_history(run_dir(lab) / "history.csv")) >= change.generation,
               120, what="the generation it took effect")
    rows = read_history(run_dir(lab) / "history.csv")
    assert rows[change.generation - 1].stretch == change.stretch
    assert rows[change.generation - 2].stretch == change.stretch - 1
    tab(page, "Run")
    legend = page.locator(".uplot").filter(has_text="Fitness per generation").first
    mark = f"g{change.generation}: mutation rate 0.05 -> 0.1"
    wait_until(lambda: mark in legend.inner_text(), 60,
               what=f"the mark {mark!r} on the chart (legend: {legend.inner_text()!r})")


def test_after_a_change_that_lowers_fitness_the_earlier_best_is_kept_and_replays(
        page, lab, tmp_path):
    tab(page, "Settings")
    page.get_by_text("Fitness", exact=True).first.click()  # open the folder
    type_into(page, "window (s)", "1")  # a third of the window: every fitness falls
    change = wait_until(lambda: next((c for c in read_changes(run_dir(lab))
                                      if c.key == "fitness.seconds"), None), 30,
                        what="the window change")
    wait_until(lambda: generations(lab) >= change.generation + 1, 120,
               what="two generations under it")
    snap = lab.engine.snapshot()
    best_before = next(s for s in snap.stretches if s.stretch == change.stretch - 1)
    assert snap.stretches[-1].fitness < best_before.fitness  # fitness fell ...
    best = load_genome(run_dir(lab) / "best.yaml")
    assert best.result["fitness"] >= best_before.fitness  # ... best.yaml did not
    assert best.result["stretch"] < change.stretch
    tab(page, "Files")
    choice = page.locator('label:text-is("Best of")').first.get_attribute("for")
    page.locator(f'[id="{choice}"]').click()
    page.get_by_role("option", name=re.compile(rf"^stretch {best_before.stretch},")).click()
    with page.expect_download(timeout=60_000) as download:
        page.get_by_role("button", name="Download best genome", exact=True).click()
    path = tmp_path / download.value.suggested_filename
    download.value.save_as(path)
    saved = load_genome(path)
    assert saved.result["stretch"] == best_before.stretch
    assert saved.result["fitness"] == best_before.fitness
    assert simulate([saved.genome], saved.config)[0].fitness == saved.result["fitness"]
    assert (run_dir(lab) / stretch_file(best_before.stretch)).is_file()
    shots(page, "Files", "tuning-files")


def test_the_runs_tab_lists_a_runs_changes_in_order(page, lab):
    tab(page, "Runs")
    name = run_dir(lab).name
    choice = page.locator('label:text-is("Run")').first.get_attribute("for")
    page.locator(f'[id="{choice}"]').click()
    page.get_by_role("option", name=name, exact=True).click()
    listed = page.get_by_text("Changes of settings", exact=True).first
    listed.wait_for(timeout=30_000)
    text = listed.locator("xpath=..").inner_text()
    keys = [c.key for c in read_changes(run_dir(lab))]
    at = [-1]
    for k in keys:  # each change listed after the one before it
        at.append(text.find(k, at[-1] + 1))
    assert all(i >= 0 for i in at[1:]), (keys, text)
    assert "nan" not in lab.lab.runs.table.content
    # the settings list stays open while the table is redrawn as the run grows
    kept = 'details[data-keep="runs-settings"]'
    page.locator(kept).first.locator("summary").click()
    wait_until(lambda: page.locator(kept).first.evaluate("e => e.open"), 10,
               what="the list to open")
    drawn = lab.lab.runs.table.content
    wait_until(lambda: lab.lab.runs.table.content != drawn, 180,
               what=f"the table to be redrawn (the run: {lab.engine.status})")
    generation = re.search(r"(\d+)/2000", lab.lab.runs.table.content).group(1)
    wait_until(lambda: f"{generation}/2000" in page.locator(kept).first.locator(
        "xpath=..").inner_text(), 30, what="the page to show the redrawn table")
    assert page.locator(kept).first.evaluate("e => e.open")
    shots(page, "Runs", "tuning-runs")
    tab(page, "Run")
    shots(page, "Run", "tuning-run")
    page.get_by_role("button", name="Pause", exact=True).click()
    wait_until(lambda: lab.engine.status.state == "paused", 60, what="pause")


def test_choosing_cma_es_starts_a_run_of_it_drawn_against_evaluations(page, lab):
    from test_lab_tour import choose

    tab(page, "Settings")
    page.get_by_text("Search", exact=True).first.click()  # open the folder
    choose(page, "search", "cma-es")
    wait_until(lambda: lab.engine.status.pending.get("search.algorithm") == "cma-es", 30,
               what="search.algorithm pending until Reset")
    tab(page, "Run")
    before = run_dir(lab)
    page.get_by_role("button", name="Reset (same seed)", exact=True).click()
    wait_until(lambda: run_dir(lab) != before, 60, what="a new run")
    page.get_by_role("button", name="Start", exact=True).click()
    history = run_dir(lab) / "history.csv"
    rows = wait_until(lambda: len(read_history(history)) >= 3 and read_history(history), 180,
                      what="3 CMA-ES generations")
    assert config_yaml(lab).search.algorithm == "cma-es"
    per_generation = rows[0].evaluations  # CMA-ES' default population at 2 segments: 14
    assert per_generation == 14 and rows[2].evaluations == 3 * per_generation
    chart = page.locator(".uplot").filter(has_text="Fitness per generation").first
    wait_until(lambda: "evaluations" in chart.inner_text(), 60,
               what=f"the chart against evaluations (it reads {chart.inner_text()!r})")
    assert input_for(page, "plot against").input_value() == "evaluations"
    wait_until(lambda: lab.lab.run.fitness_plot.data[0][:3].tolist() == [14, 28, 42], 60,
               what="the chart's x: the evaluations of history.csv")
    page.screenshot(path=ARTIFACTS / "tuning-cma-es.png")
    page.get_by_role("button", name="Pause", exact=True).click()
    wait_until(lambda: lab.engine.status.state == "paused", 60, what="pause")


FITS_THE_WINDOW = """() => [...document.querySelectorAll('button')].every(b => {
    const r = b.getBoundingClientRect();
    return r.width === 0 || r.right <= window.innerWidth; })"""


def shots(page, name: str, stem: str) -> None:
    """The tab at the two window sizes the docs show (docs/images/tab-*.png)."""
    for width, height in ((1500, 950), (1280, 720)):
        page.set_viewport_size({"width": width, "height": height})
        tab(page, name)
        # the panel lays itself out again after a resize: until then it overflows the window
        page.wait_for_function(FITS_THE_WINDOW, timeout=30_000)
        page.screenshot(path=ARTIFACTS / f"{stem}-{width}.png")
    page.set_viewport_size(VIEWPORT)


def test_a_refusal_that_names_another_setting_is_one_line_and_changes_nothing(page, lab):
    # search.fitness_emitters counts CMA-MAE's instances: at most search.emitters (5 here)
    tab(page, "Settings")
    label = page.locator("label").filter(has_text="instances ranking by fitness").first
    if not label.is_visible():
        page.get_by_text("Search", exact=True).first.click()  # open the folder
    box = type_into(page, label, "9")
    page.get_by_text("search.fitness_emitters counts cma-mae instances: at most "
                     "search.emitters (5); got 9").first.wait_for(timeout=20_000)
    wait_until(lambda: box.input_value() == "0", 20, what="the box back to 0")
    assert "search.fitness_emitters" not in lab.engine.status.pending
    assert lab.engine.config.search.fitness_emitters == 0
    type_into(page, label, "2")  # allowed: it waits for a new run, as the grid does
    wait_until(lambda: lab.engine.status.pending.get("search.fitness_emitters") == 2, 30,
               what="search.fitness_emitters 2 pending until Reset")
    assert lab.engine.config.search.fitness_emitters == 0
    page.screenshot(path=ARTIFACTS / "tuning-fitness-emitters.png")
