"""The lab as a lab, in headless Chromium: runs compared, the whole population, diversity,
ancestry, steering by hand, the gait, and the second physics engine. One small fast lab
(2 segments, population 40, a 5 s window) for the module; assertions go through the run directory or the
engine where they can; screenshots to tests/artifacts/ (the README's tour uses them)."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest
from conftest import free_port, main_cli, run_cli, wait_until
from test_lab_browser import (
    ARTIFACTS,
    TEST_FPS,
    VIEWPORT,
    beam_pixels,
    canvas_png,
    chart_png,
    colour_pixels,
    in_view,
    input_for,
    lab_page,
    playing,
    tab,
)

from creepture_lab.lab.population_panel import member_label
from creepture_lab.lab.scene import CAMERA_LOOK_AT, LANE_WIDTH, PICKED_COLOUR
from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome, SavedGenome
from creepture_lab.model.simulation import simulate
from creepture_lab.runs.changes import BESTS_DIR
from creepture_lab.runs.run import read_history
from creepture_lab.runs.rundir import read_records, read_steering

pytestmark = pytest.mark.browser
playwright_api = pytest.importorskip("playwright.sync_api")
pytest.importorskip("Box2D")

POPULATION = 40
CONFIG = LabConfig().with_overrides({"body.segments": 2, "ga.generations": 2000,
                                     "ga.population": POPULATION, "ga.elites": 12,
                                     "fitness.seconds": 5.0})


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    from creepture_lab.lab.server import LabServer

    out = tmp_path_factory.mktemp("tour")
    # another run under the same --out, written by evolve: the Runs tab lists it
    proc = main_cli("evolve", "--segments", 2, "--population", 16, "--elites", 4,
                    "--generations", 4, "--seed", 4, "--workers", 1, "--out", out / "by-evolve")
    assert proc.returncode == 0, proc.stderr
    server = LabServer(CONFIG, host="127.0.0.1", port=free_port(), out=out, workers=2,
                       fps=TEST_FPS)
    yield server
    server.close()


@pytest.fixture(scope="module")
def page(lab, tmp_path_factory):
    with lab_page(lab, tmp_path_factory.mktemp("profile"), CONFIG.ga.generations) as page:
        page.get_by_role("button", name="Start", exact=True).click()
        wait_until(lambda: lab.engine.status.generation >= 8, 240, what="8 generations")
        yield page


def run_dir(lab):
    return lab.engine.snapshot().run


def choose(page, label, option, exact=True):
    """Pick ``option`` in the dropdown labelled ``label``."""
    input_for(page, label).click()
    page.get_by_role("option", name=option, exact=exact).click()


def propose_for_reset(page, lab, folder, label, key, option):
    """On the Settings tab, choose ``option`` for a setting that waits for a Reset; wait
    until the engine holds it pending."""
    tab(page, "Settings")
    page.get_by_text(folder, exact=True).first.click()  # open the folder
    choose(page, label, option)
    wait_until(lambda: lab.engine.status.pending.get(key) == option, 30,
               what=f"the pending {key}")


def reset_and_start(page, lab):
    """Reset (same seed) on the Run tab, wait for the new run directory, and Start it."""
    before = run_dir(lab)
    page.get_by_role("button", name="Reset (same seed)", exact=True).click()
    wait_until(lambda: run_dir(lab) != before, 60, what="a new run")
    page.get_by_role("button", name="Start", exact=True).click()


def shown(lab, labels, timeout=120):
    """Wait until the playback shows a recording of these lanes; return it."""
    pb = lab.lab.playback
    wait_until(lambda: pb.playback.recording is not None and not pb.playback.recording.grid
               and pb.playback.recording.labels == labels, timeout, what=f"{labels}")
    return pb.playback.recording


def test_diversity_is_charted_and_written_and_falls_as_the_run_converges(page, lab):
    wait_until(lambda: lab.engine.status.generation >= 16, 240, what="16 generations")
    rows = read_history(run_dir(lab) / "history.csv")
    header = (run_dir(lab) / "history.csv").read_text().splitlines()[0].split(",")
    assert {"weight_diversity", "state_spread"} <= set(header)
    first, last = rows[0], rows[-1]
    assert 0.6 < first.weight_diversity < 0.72  # random weights in {-1, 0, 1}: 2/3 differ
    assert last.weight_diversity < first.weight_diversity - 0.05
    assert last.state_spread < first.state_spread
    tab(page, "Run")
    assert chart_png(page, "Genotype diversity")


def test_a_favourite_of_low_fitness_passes_into_the_next_generations_elites(page, lab):
    tab(page, "Run")
    page.get_by_role("button", name="Pause", exact=True).click()
    wait_until(lambda: lab.engine.status.state == "paused", 60, what="pause")
    pop = lab.engine.snapshot().population
    worst = len(pop.fitness) - 1
    # the panel has this generation (its events come through the relay, later on a busy
    # machine): a favourite of an earlier one is refused as over
    wait_until(lambda: lab.lab.population._pop is not None and
               lab.lab.population._pop.generation == pop.generation, 60,
               what="the Population tab to have the paused generation")
    tab(page, "Population")
    label = member_label(pop, worst)  # as this generation labels it (not an earlier one)
    choose(page, "Member", re.compile("^" + r"\s+".join(map(re.escape, label.split())) + "$"),
           exact=None)
    page.get_by_role("button", name="Mark as favourite", exact=True).click()
    page.get_by_text(f"Favourites for the next generation: #{worst + 1}").wait_for(
        timeout=30_000)
    generation = pop.generation
    tab(page, "Run")
    page.get_by_role("button", name="Step", exact=True).click()
    wait_until(lambda: lab.engine.status.generation == generation + 1, 120, what="a step")
    steering = read_steering(run_dir(lab) / "steering.jsonl")
    assert steering[generation + 1] == [worst]
    record = [r for r in read_records(run_dir(lab) / "generations.bin")
              if int(r["generation"]) == generation + 1][0]
    carried = np.flatnonzero(record["favourite"])
    assert len(carried) == 1 and record["parent"][carried[0]] == worst
    assert record["carried"][carried[0]]
    assert record["fitness"][carried[0]] == pop.fitness[worst]  # the very same member
    assert pop.fitness[worst] < pop.fitness[pop.elites - 1]     # not an elite on fitness
    # The run stays paused for the views that follow: a running GA holds both cores, which
    # the software-rendered page and the playback's recordings need.


def test_two_runs_overlaid_in_one_chart_with_a_legend(page, lab):
    tab(page, "Runs")
    table = page.get_by_text("by-evolve", exact=True).first
    table.wait_for(timeout=30_000)
    # nothing ticked: a hint, not an empty chart
    hint = page.get_by_text("Tick a run above to overlay its curves").first
    hint.wait_for(timeout=30_000)
    chart = page.locator(".uplot").filter(has_text="Best fitness (solid)")
    assert not chart.first.is_visible()
    # the settings column: the short form, the whole list on hover
    cell = page.locator("td", has_text="segments 2 · population 16 · +3").first
    assert "ga.seed 4" in cell.get_attribute("title", timeout=30_000)
    for name in ("by-evolve", "run-001"):
        # viser breaks long labels with <wbr>: match the label's text, not its markup
        label = page.locator("label").filter(has_text=re.compile(rf"^{name}$")).first
        page.locator(f'[id="{label.get_attribute("for")}"]').check()
    for name in ("by-evolve", "run-001"):
        chart.get_by_text(f"{name} fitness").first.wait_for(timeout=30_000)
        chart.get_by_text(f"{name} distance").first.wait_for(timeout=30_000)
    assert {r.name for r in lab.lab.runs.ticked()} == {"by-evolve", "run-001"}
    hint.wait_for(state="hidden", timeout=30_000)
    page.screenshot(path=ARTIFACTS / "tour-runs.png")


def test_the_whole_population_is_in_the_scene(page, lab):
    tab(page, "Population")
    page.get_by_role("button", name="Show the whole population", exact=True).click()
    scene = lab.lab.scene
    wait_until(lambda: scene.grid and scene.count == POPULATION, 120, what="the population view")
    # count creatures in the scene: one instance per beam, per circle, per marker
    assert len(scene.beams.batched_positions) == POPULATION * 2
    assert len(scene.circles.batched_positions) == POPULATION * 4
    assert len(scene._lane_labels) == POPULATION
    pop = lab.engine.snapshot().population
    assert pop is not None and len(pop.fitness) == POPULATION
    wait_until(lambda: beam_pixels(canvas_png(page)) > 50, 60, 0.5,
               "the population drawn")
    page.screenshot(path=ARTIFACTS / "tour-population.png")
    # the next test picks a member in this grid, then goes back to one creature


def page_camera(lab):
    """The camera of the module's one page."""
    return wait_until(lambda: next(iter(lab.server.get_clients().values()), None), 30,
                      what="the page's client").camera


def test_a_picked_member_is_framed_in_the_grid_and_the_camera_goes_to_it(page, lab):
    scene = lab.lab.scene
    tab(page, "Population")
    if not (scene.grid and scene.count == POPULATION):
        page.get_by_role("button", name="Show the whole population", exact=True).click()
        wait_until(lambda: scene.grid and scene.count == POPULATION, 120,
                   what="the population view")
    camera = page_camera(lab)
    page.set_viewport_size({"width": 1500, "height": 950})  # the docs' size
    try:
        for rank in (2, 6):  # the second pick moves the frame
            choose(page, "Member", re.compile(rf"^#{rank + 1}\s"), exact=None)
            wait_until(lambda: scene.picked == rank, 30, what=f"#{rank + 1} picked")
            frame = lab.server.scene.get_handle_by_name("/world/picked")
            points = np.asarray(frame.points).reshape(-1, 3)
            lane, dx = scene.placement.lane_y[rank], scene.placement.dx[rank]
            assert lane - LANE_WIDTH / 2 < points[:, 1].min() < lane  # its lane alone
            assert lane < points[:, 1].max() < lane + LANE_WIDTH / 2
            assert points[:, 0].min() < dx < points[:, 0].max()
            look = scene.close_view(rank)[1]
            wait_until(lambda: np.allclose(camera.look_at, look, atol=0.5), 30,
                       what="the camera at the member")
            # what the page draws: the frame's colour (unlit lines) round the member
            wait_until(lambda: colour_pixels(canvas_png(page), PICKED_COLOUR, 60) > 300, 60,
                       0.5, "the frame drawn")
        page.mouse.move(5, 5)  # no tooltip in the screenshot
        page.screenshot(path=ARTIFACTS / "tab-population-picked.png")
        choose(page, "Member", "-")
        wait_until(lambda: lab.server.scene.get_handle_by_name("/world/picked") is None, 30,
                   what="the frame gone")
        assert scene.picked is None
    finally:
        page.set_viewport_size(VIEWPORT)
    # Back to one creature, set from the server: a software-rendered page drawing 100
    # creatures takes most of a minute to answer clicks (the dropdown is tested elsewhere).
    lab.lab.playback.show_mode.value = "best so far"
    lab.lab.playback.refresh()
    shown(lab, ("best so far",))


def test_the_champions_ancestry_lists_earlier_generations(page, lab):
    tab(page, "Population")
    line = lab.engine.ancestry(0)
    assert len(line) >= 10 and line[0].generation == lab.engine.snapshot().population.generation
    table = page.locator("table").filter(has_text="came from")
    table.wait_for(timeout=30_000)
    generations = [int(x) for x in re.findall(r"^\s*(\d+)\s", table.inner_text(), re.M)]
    assert len(generations) >= 5 and min(generations) < max(generations) - 3
    x, y = lab.lab.population.ancestry_plot.data  # the run goes on: one generation or more on
    assert len(x) >= len(line) - 1 and np.all(np.diff(x) == 1) and x[-1] >= line[0].generation


def test_the_footfall_diagram_shows_what_the_simulation_measured(page, lab):
    tab(page, "Playback")
    if lab.lab.playback.show_mode.value != "best so far":
        choose(page, "Show", "best so far")
    pb = lab.lab.playback
    rec = shown(lab, ("best so far",))
    genome, config = lab.engine.snapshot().best
    truth = simulate([genome], config, times=(20.0,), record=True)[0]
    shares = truth.contacts.mean(axis=0)
    expected = "ground contact of each circle (tail first): " + ", ".join(
        f"{100 * s:.0f} %" for s in shares)
    page.get_by_text(expected).first.wait_for(timeout=30_000)  # what the page says
    # and the chart's own bars: a circle's bar is drawn exactly where it touched
    wait_until(lambda: pb._charts_for == id(rec), 30, what="the gait charts")
    x, feet = pb._series[1]
    idx = np.round(x / rec.dt).astype(int)
    for j, lane in enumerate(feet):
        assert np.array_equal(~np.isnan(lane), truth.contacts[idx, j])
    assert chart_png(page, "Footfall")
    for title in ("Joint angles", "CPG outputs"):  # drawn (a screenshot each costs 13 s here)
        box = page.locator(".uplot").filter(has_text=title).first.bounding_box(timeout=30_000)
        assert box is not None and box["width"] > 50 and box["height"] > 50, title
    assert "<svg" in pb.network.content and pb.network.content.count("<circle") == 4
    page.screenshot(path=ARTIFACTS / "tour-gait.png", full_page=True)


def uplot_axes(page, title):
    """What uPlot drew on the axes of the chart with this title: for each axis its tick
    values as numbers and their labels as drawn (uPlot paints them on its canvas)."""
    return page.evaluate("""title => {
        const all = Object.values(window.__viserTestpoints?.uplots ?? {});
        const t = all.find(t => t.chart.root.querySelector('.u-title')?.textContent === title);
        return t ? t.chart.axes.map(a => ({splits: a._splits ?? [], values: a._values ?? []}))
                 : null;
    }""", title)


CHARTS = ("CPG outputs (eq. 5) of the shown creature",
          "Footfall: where each circle touches the ground", "Joint angles (circle - beam)")


def test_the_gait_charts_number_seconds_and_whole_circles_and_count_joints_from_one(page, lab):
    pb = lab.lab.playback
    for plot in (pb.cpg_plot, pb.footfall_plot, pb.angle_plot):  # the steps sent to uPlot
        assert all(float(i).is_integer() for i in plot.axes[0]["incrs"])
    assert all(float(i).is_integer() for i in pb.footfall_plot.axes[1]["incrs"])
    # 4 segments: 8 circles, whose rows uPlot's own steps labelled 2.5, 5, 7.5
    config = LabConfig()
    assert config.body.segments == 4
    tab(page, "Playback")
    pb.show_genome(Genome.random(4, np.random.default_rng(36)), config, "four segments")
    rec = shown(lab, ("four segments",))
    wait_until(lambda: pb._charts_for == id(rec), 60, what="the gait charts")

    def drawn():
        axes = [uplot_axes(page, title) for title in CHARTS]
        ready = all(a is not None and len(a[0]["splits"]) >= 2 for a in axes) and \
            max(axes[1][1]["splits"]) > 4  # the 8 circles' chart, not the 4 before
        return axes if ready else None
    page.set_viewport_size({"width": 1500, "height": 950})  # the docs' size
    try:
        axes = wait_until(drawn, 120, 0.5, "the charts' axes")
        for title, (seconds, _) in zip(CHARTS, axes):  # numbered, in whole seconds
            assert seconds["values"] and all(re.fullmatch(r"\d+", v) for v in
                                             seconds["values"]), (title, seconds)
        rows = axes[1][1]["splits"]
        assert all(float(r).is_integer() and 1 <= r <= 8 for r in rows), rows
        chart = page.locator(".uplot").filter(has_text=CHARTS[0]).first
        for j in range(1, 9):
            chart.get_by_text(f"joint {j}", exact=True).first.wait_for(timeout=30_000)
        assert chart.get_by_text("joint 0", exact=True).count() == 0
        assert '>1</text>' in pb.network.content and '>0</text>' not in pb.network.content
        chart.evaluate("e => e.scrollIntoView({block: 'start'})")
        page.screenshot(path=ARTIFACTS / "playback-axes.png")
    finally:
        page.set_viewport_size(VIEWPORT)
        pb.show_mode.value = "best so far"
        pb.refresh()
    shown(lab, ("best so far",))


def test_following_again_while_paused_brings_the_creature_back_at_once(page, lab):
    pb, scene = lab.lab.playback, lab.lab.scene
    tab(page, "Playback")
    if pb.show_mode.value != "best so far":
        choose(page, "Show", "best so far")
    rec = shown(lab, ("best so far",))
    playing(lab, False)
    follows = input_for(page, "Camera follows")
    follows.uncheck()
    wait_until(lambda: not pb.playback.follow, 30, what="follow off")
    pb.playback.seek(rec.seconds / 2)  # draws that frame, where it is: the world stays put
    camera = page_camera(lab)

    def shown_creature():
        return np.asarray(scene.beams.batched_positions) + scene.world.position
    away = float(shown_creature()[:, 0].mean()) + 30.0  # the user looks elsewhere
    camera.position, camera.look_at = (away, -40.0, 12.0), (away, 0.0, 2.5)
    assert abs(shown_creature()[:, 0].mean() - camera.look_at[0]) > 20  # out of sight

    def centred():  # paused: no tick redraws, the click alone must
        off = shown_creature().mean(axis=0) - camera.look_at
        return abs(off[0]) < 1.5 and abs(off[2]) < 4 and in_view(camera, shown_creature()).all()
    follows.check()
    wait_until(centred, 30, 0.1, "the creature back where the camera looks")
    assert pb.playback.follow and np.allclose(camera.look_at, CAMERA_LOOK_AT, atol=1e-3)


def test_both_engines_side_by_side(page, lab):
    tab(page, "Playback")
    choose(page, "Show", "both engines side by side")
    rec = shown(lab, ("pymunk", "box2d"))
    assert lab.lab.scene.count == 2 and not lab.lab.scene.grid
    assert rec.frames.shape[0] == 2 and not np.array_equal(rec.frames[0], rec.frames[1])
    page.get_by_text(re.compile(r"box2d.*fitness")).first.wait_for(timeout=30_000)
    wait_until(lambda: beam_pixels(canvas_png(page)) > 100, 60, 0.5, "both creatures drawn")
    page.screenshot(path=ARTIFACTS / "tour-engines.png")


def test_the_engine_dropdown_waits_for_a_reset_then_the_run_is_on_box2d(page, lab, tmp_path):
    propose_for_reset(page, lab, "Body", "physics engine", "body.engine", "box2d")
    tab(page, "Run")
    page.get_by_text(re.compile(r"Pending until Reset: .*body\.engine = box2d")).first.wait_for(
        timeout=30_000)
    reset_and_start(page, lab)
    wait_until(lambda: (run_dir(lab) / "best.yaml").exists(), 120, what="a box2d generation")
    # the run goes on and rewrites best.yaml: replay the very text read here
    text = (run_dir(lab) / "best.yaml").read_text()
    saved = SavedGenome.from_yaml(text)
    assert saved.config.body.engine == "box2d"
    (tmp_path / "best.yaml").write_text(text)
    replay = json.loads(run_cli("replay", tmp_path / "best.yaml", "--json").stdout)
    assert replay["fitness"] == saved.result["fitness"]


def servo_stretch_best(run):
    """The file of the stretch best measured with servo joints, once there is one."""
    for path in sorted((run / BESTS_DIR).glob("stretch-*.yaml")):
        text = path.read_text()
        if text and SavedGenome.from_yaml(text).config.body.drive == "servo":
            return path
    return None


def test_the_joint_drive_dropdown_puts_the_next_generations_on_servo_joints(page, lab):
    tab(page, "Settings")
    if not input_for(page, "joint drive").is_visible():
        page.get_by_text("Body", exact=True).first.click()  # open the folder
    choose(page, "joint drive", "servo")
    page.mouse.move(5, 5)  # no tooltip over the dropdown in the screenshot
    # a new drive starts a stretch, whose best is kept in bests/: best.yaml stays the best
    # of all stretches, which a servo gait need not beat
    servo_best = wait_until(lambda: servo_stretch_best(run_dir(lab)), 120,
                            what="a stretch best measured with servo joints")
    page.screenshot(path=ARTIFACTS / "tour-servo.png")
    saved = SavedGenome.from_yaml(servo_best.read_text())
    assert "drive: servo" in (run_dir(lab) / "config.yaml").read_text()
    servo = simulate([saved.genome], saved.config)[0]
    assert servo.fitness == saved.result["fitness"]
    speed = simulate([saved.genome], saved.config.with_value("body.drive", "speed"))[0]
    assert speed.distance != servo.distance


def test_the_archive_tab_maps_a_map_elites_run_and_a_click_plays_a_cell(page, lab):
    from creepture_lab import Repertoire

    tab(page, "Archive")
    page.get_by_text("No map: this run is a GA run").first.wait_for(timeout=30_000)
    propose_for_reset(page, lab, "Search", "search", "search.algorithm", "map-elites")
    tab(page, "Run")
    reset_and_start(page, lab)
    wait_until(lambda: len(read_history(run_dir(lab) / "history.csv")) >= 2, 180,
               what="two map-elites generations")
    page.get_by_role("button", name="Pause", exact=True).click()
    wait_until(lambda: lab.engine.status.state == "paused", 120, what="the pause")
    rep = Repertoire.load(run_dir(lab))
    tab(page, "Archive")
    cells = page.locator("rect.cell")
    wait_until(lambda: cells.count() == len(rep), 60, what="the map's cells")
    assert 0 < len(rep) < rep.dims[0] * rep.dims[1]  # empty cells are not drawn
    page.get_by_text(f"{len(rep)} of {rep.dims[0] * rep.dims[1]}").first.wait_for(timeout=30_000)
    cell = cells.nth(len(rep) // 2)
    i, j = map(int, cell.get_attribute("data-cell").split(","))
    cell.click()
    rec = shown(lab, (f"cell {i},{j}  {rep.fitness[rep.row((i, j))]:.1f}",))
    replay = simulate([rep.genome((i, j))], rep.config)[0]
    assert rec.fitness[0] == replay.fitness == rep.fitness[rep.row((i, j))]
    page.screenshot(path=ARTIFACTS / "tab-archive.png")
    # break the body and let the map find a gait that still works, trial by trial
    box = page.locator('label:text-is("Damage to adapt to")').first.locator(
        "xpath=ancestor::div[contains(@class, 'mantine-Flex-root')][1]//input")
    box.fill("dead:1")
    page.get_by_role("button", name="Adapt to the damage").click()
    page.get_by_text(re.compile(r"found cell \d+,\d+")).first.wait_for(timeout=120_000)
    rec = wait_until(lambda: (lambda r: r if r is not None and r.labels[0].startswith("found")
                              else None)(lab.lab.playback.playback.recording), 120,
                     what="the gait found, playing")
    assert rec.config.body.damage == "dead:1"
    trials = re.findall(r"trial \d+: cell (\d+),(\d+): fitness (\S+)",
                        lab.lab.archive.trials.content)
    assert 1 <= len(trials) <= 20
    found = re.search(r"found cell (\d+),(\d+)", lab.lab.archive.trials.content).groups()
    best = max(trials, key=lambda t: float(t[2]))
    assert found == best[:2]  # the best trial is the gait found
    page.screenshot(path=ARTIFACTS / "tab-archive-recovery.png")
