"""The lab end to end in headless Chromium (Debian's /usr/bin/chromium, driven by Playwright).

One lab runs for the whole module, with the paper's Table 1 and 2 (2 segments, population
100), evolving in worker processes while the tests drive the page. Screenshots and measurements go
to tests/artifacts/.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, free_port, run_cli, wait_until

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
ARTIFACTS = ROOT / "tests" / "artifacts"
# Playback frames a second in the test labs: every frame is one the software-rendered page
# draws on the two cores the GA and the other tests share (the lab's default is 30).
TEST_FPS = 10
# The page's size: every frame a software renderer draws costs in proportion to its pixels,
# and an open page draws one a second even when nothing moves (viser's heartbeat).
VIEWPORT = {"width": 1200, "height": 760}

pytestmark = pytest.mark.browser

if not Path(CHROMIUM).exists() or os.environ.get("CREEPTURE_SKIP_BROWSER"):
    if os.environ.get("CREEPTURE_REQUIRE_BROWSER"):
        raise RuntimeError(f"browser tests required but {CHROMIUM} is missing")
    pytest.skip(f"{CHROMIUM} not installed (apt-get install chromium)", allow_module_level=True)

playwright_api = pytest.importorskip("playwright.sync_api")
Image = pytest.importorskip("PIL.Image")




def beam_pixels(png: bytes) -> int:
    """Pixels of the creature's beams: orange to tan under any lighting (not the beige ground,
    not the red start line)."""
    r, g, b = np.moveaxis(np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int), 2, 0)
    return int(((r > 140) & (r - b > 70) & (g > 80) & (g < r - 15)).sum())


def canvas_png(page) -> bytes:
    """A screenshot of the 3D view. Clipped from the page, not an element screenshot: a
    canvas that animates is never 'stable', which Playwright's element screenshot waits for."""
    canvas = page.locator("div[data-camera-controls-version] canvas").first
    box = canvas.bounding_box(timeout=30_000)
    assert box is not None, "no 3D view"
    return page.screenshot(clip=box, timeout=30_000)


def colour_pixels(png: bytes, rgb: tuple[int, int, int], tol: int = 40) -> int:
    img = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    return int((np.abs(img - np.array(rgb)).sum(axis=2) < tol).sum())


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    from creepture_lab.lab.server import LabServer
    from creepture_lab.model.config import LabConfig

    out = tmp_path_factory.mktemp("lab")
    # Table 1 and 2 as the paper has them; 2 segments and a 5 s fitness window, so a
    # generation costs an eighth of the paper's on the CI machine's two cores
    config = LabConfig().with_overrides({"body.segments": 2, "fitness.seconds": 5.0})
    server = LabServer(config, host="127.0.0.1", port=free_port(), out=out, workers=2,
                       fps=TEST_FPS)
    yield server
    server.close()




@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    with playwright_api.sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            str(tmp_path_factory.mktemp("chromium-profile")), executable_path=CHROMIUM,
            headless=True, args=ARGS, viewport=VIEWPORT,
            accept_downloads=True)
        yield ctx
        ctx.close()


@pytest.fixture(scope="module")
def page(lab, browser):
    ARTIFACTS.mkdir(exist_ok=True)
    page = browser.new_page()
    page.goto(lab.url)
    page.get_by_text(re.compile(r"generation\s+0\s*/\s*150")).wait_for(timeout=60_000)
    dismiss_webgl_notice(page)
    playing(lab, False)
    return page


@contextlib.contextmanager
def lab_page(lab, profile, generations: int):
    """A page of ``lab`` in a Chromium of its own, loaded (the status says generation 0 of
    ``generations``), the WebGL notice closed and the playback paused."""
    ARTIFACTS.mkdir(exist_ok=True)
    with playwright_api.sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            str(profile), executable_path=CHROMIUM, headless=True, args=ARGS,
            viewport=VIEWPORT, accept_downloads=True)
        try:
            page = ctx.new_page()
            page.goto(lab.url)
            page.get_by_text(re.compile(rf"generation\s+0\s*/\s*{generations}")).wait_for(
                timeout=60_000)
            dismiss_webgl_notice(page)
            playing(lab, False)  # each test that needs it moving turns it on
            yield page
        finally:
            ctx.close()


def playing(lab, on: bool) -> None:
    """Play or pause the lab's playback (its Play checkbox). While it plays, every open page
    renders without a pause (viser renders for 250 ms after each scene update), which on
    these two software-rendering cores starves the GA and the other tests: the tests that
    need it moving turn it on."""
    lab.lab.playback.playing.value = on    # what the page shows (a server-side assignment
    lab.lab.playback.playback.playing = on  # is not a client's, so the panel leaves it)


def dismiss_webgl_notice(page, timeout: float = 10_000):
    """Close the 'Software WebGL rendering detected' notice that covers screenshots: viser
    shows it once the canvas has its WebGL context, so wait for it (up to ``timeout`` ms)."""
    page.locator("div[data-camera-controls-version] canvas").first.wait_for(timeout=60_000)
    notice = page.get_by_text("Software WebGL rendering detected").first
    try:
        notice.wait_for(timeout=timeout)
    except playwright_api.TimeoutError:
        return  # a hardware-rendered page shows none
    close = notice.locator("xpath=ancestor::*[.//button][1]//button").first

    def closed() -> bool:
        # on a loaded machine the notice can be re-rendered while a click waits for it to
        # be stable: click again until it is gone
        try:
            close.click(timeout=10_000)
        except playwright_api.Error:
            pass
        return not notice.is_visible()

    wait_until(closed, 90, what="the WebGL notice to close")


def tab(page, name):
    """Open a tab and wait until the page shows it selected."""
    target = page.get_by_role("tab", name=name, exact=True)
    target.click()
    wait_until(lambda: target.get_attribute("aria-selected") == "true", 30,
               what=f"the {name} tab")


def input_for(page, label):
    """The element viser labels ``label`` (its id is in the label's for attribute)."""
    target = page.locator(f'label:text-is("{label}")').first.get_attribute("for")
    return page.locator(f'[id="{target}"]')


def number_box(page, label):
    """The box a number is typed into: a slider's own box, a number input, or a text box
    (which viser gives no id: the input in the label's row). ``label``: its text, or the
    label itself (viser breaks "CMA-MAE" with a <wbr>, which :text-is does not match)."""
    name = page.locator(f'label:text-is("{label}")').first if isinstance(label, str) \
        else label
    el = page.locator(f'[id="{name.get_attribute("for")}"]')
    if el.count() == 0:
        return name.locator("xpath=ancestor::div[contains(@class,'mantine-Flex-root')][1]"
                            ).locator("input").first
    if el.evaluate("e => e.tagName") == "INPUT":
        return el
    return page.locator(f'[id="{el.get_attribute("id")}"] + .mantine-NumberInput-root input')


def chart_png(page, title):
    """A screenshot of the chart with this title. Retried for up to 45 s: a chart is rebuilt
    as it grows, and with both cores busy a software-rendered page can be slow to give a
    frame; the last reason is in the error."""
    chart = page.locator(".uplot").filter(has_text=title).first
    end, reason = time.monotonic() + 45, "never tried"
    while time.monotonic() < end:
        try:
            # the panel scrolls; a chart whose cursor moves is never "stable" for Playwright's
            # own scrolling, so scroll it by script
            chart.evaluate("e => e.scrollIntoView({block: 'center'})", timeout=5000)
            box = chart.bounding_box(timeout=5000)
            if box and box["width"] > 50 and box["height"] > 50:
                return page.screenshot(clip=box, timeout=20_000)
            reason = f"bounding box {box}"
        except playwright_api.Error as exc:  # detached mid-rebuild, or no frame in time
            reason = str(exc).splitlines()[0]
        page.wait_for_timeout(250)
    page.screenshot(path=ARTIFACTS / "missing-chart.png")
    raise AssertionError(f"could not capture the chart {title!r}: {reason} "
                         "(see missing-chart.png)")


def test_page_loads_and_connects(page, lab):
    tab(page, "Run")
    assert page.get_by_text("Creepture Lab", exact=False).first.is_visible()
    assert page.get_by_text("idle").first.is_visible()
    assert page.locator("div[data-camera-controls-version] canvas").count() == 1
    page.screenshot(path=ARTIFACTS / "lab-panel.png")


PAPER_VALUES = {"tau": 0.6, "tau'": 0.6, "beta": 5.5, "w0": 2, "ue": 1, "m1": 700, "m2": 700,
                "population": 100, "max generations": 150, "elites": 30,
                "crossover rate": 0.7, "mutation rate": 0.05, "mutation range": 0.01}


def test_table_1_and_2_controls_show_the_papers_values(page):
    tab(page, "Settings")
    for label, value in PAPER_VALUES.items():
        box = number_box(page, label)
        assert float(box.input_value().replace(",", "")) == pytest.approx(value), label
    assert page.locator('label:text-is("crossover")').first.is_visible()
    page.screenshot(path=ARTIFACTS / "lab-settings.png")


RUN_HINT = "the fitness and diversity curves grow"


def test_start_makes_the_fitness_chart_gain_points(page, lab):
    tab(page, "Run")
    # before a generation: a hint where the charts will be, not two empty frames
    page.get_by_text(RUN_HINT).first.wait_for(timeout=30_000)
    assert not page.locator(".uplot").filter(has_text="Fitness per generation").first.is_visible()
    page.get_by_role("button", name="Start", exact=True).click()
    wait_until(lambda: lab.engine.status.generation >= 4, 120, what="4 generations")
    # the best-fitness line is drawn (the page may take a while to render on a busy machine)
    wait_until(lambda: colour_pixels(chart_png(page, "Fitness per generation"),
                                     (214, 118, 31)) > 150, 60, what="the best-fitness line")
    assert not page.get_by_text(RUN_HINT).first.is_visible()
    assert page.get_by_text("running").first.is_visible()
    page.screenshot(path=ARTIFACTS / "lab-curves.png")


def test_slider_change_is_used_by_the_engine_next_generation(page, lab):
    tab(page, "Settings")
    run_dir = Path(lab.engine.status.run)
    box = number_box(page, "mutation rate")
    # When the browser handles the edit (page clock = this machine's clock).
    box.evaluate("e => { for (const k of ['input', 'keydown']) e.addEventListener(k, "
                 "() => { window.__editedAt = window.__editedAt || Date.now(); }, true); }")
    box.fill("0.2")
    box.press("Enter")
    wait_until(lambda: any(k == "ga.mutation_rate" and v == 0.2
                           for _, k, v in lab.engine.received), 10,
               what="the server to see the change")
    seen = next(t for t, k, v in lab.engine.received if k == "ga.mutation_rate" and v == 0.2)
    sent = page.evaluate("window.__editedAt") / 1000
    generation = lab.engine.status.generation
    wait_until(lambda: "mutation_rate: 0.2" in (run_dir / "config.yaml").read_text(), 30,
               what="config.yaml to change")
    wait_until(lambda: lab.engine.status.generation >= generation + 2, 60,
               what="two more generations")
    assert lab.engine.evolution.config.ga.mutation_rate == 0.2
    assert lab.engine.evolution.search.config.ga.mutation_rate == 0.2
    _record("slider_to_server_ms", 1000 * (seen - sent))


def test_refused_value_reverts_and_notifies(page, lab):
    tab(page, "Settings")
    box = number_box(page, "elites")
    box.fill("100")  # elites must stay below the population
    box.press("Enter")
    page.get_by_text("Setting refused").first.wait_for(timeout=20_000)
    box.press("Tab")  # a focused input keeps what was typed; the page shows the revert after
    wait_until(lambda: number_box(page, "elites").input_value() == "30", 20, what="revert")
    assert lab.engine.config.ga.elites == 30 and lab.lab.settings.handles["ga.elites"].value == "30"


def _upload(page, label, name, content: bytes):
    button = page.get_by_role("button", name=label)
    button_id = button.get_attribute("id")
    page.locator(f'input[type=file][id="file_upload_{button_id}"]').set_input_files(
        {"name": name, "mimeType": "application/x-yaml", "buffer": content})


def test_malformed_upload_shows_an_error_and_the_run_goes_on(page, lab):
    tab(page, "Files")
    generation = lab.engine.status.generation
    _upload(page, "Upload genome", "broken.yaml", b"format: creepture-genome/1\nsegments: [")
    page.get_by_text("Upload refused: broken.yaml").first.wait_for(timeout=15_000)
    assert page.get_by_text("not valid YAML").first.is_visible()
    _upload(page, "Upload config", "bad-config.yaml", b"cpg:\n  tau: .nan\n")
    page.get_by_text("Upload refused: bad-config.yaml").first.wait_for(timeout=15_000)
    page.screenshot(path=ARTIFACTS / "lab-upload-error.png")
    assert lab.engine.config.cpg.tau == 0.6
    wait_until(lambda: lab.engine.status.generation > generation + 1, 60, what="the run")


def test_pause_stops_the_generation_count(page, lab):
    tab(page, "Run")
    page.get_by_role("button", name="Pause", exact=True).click()
    try:
        wait_until(lambda: lab.engine.status.state == "paused", 30, what="pause")
        paused_at = lab.engine.status.generation
        wait_until(lambda: _shown_generation(page) == paused_at, 30, what="the page to catch up")
        # long enough for a generation or two, measured on the playback's clock (3 s at
        # this lab's 10 frames a second; a generation of it takes about one)
        frames = lab.lab.playback.playback.frames_shown
        playing(lab, True)
        wait_until(lambda: lab.lab.playback.playback.frames_shown >= frames + 3 * TEST_FPS, 60,
                   what="three seconds of playback frames")
        playing(lab, False)
        assert _shown_generation(page) == paused_at == lab.engine.status.generation
    finally:
        page.get_by_role("button", name="Resume", exact=True).click()
    wait_until(lambda: _shown_generation(page) > paused_at, 60, what="resume")
    # Paused again for the tests that follow, which need no evolution: a running GA holds
    # both cores, which the software-rendered page, playback and exports need.
    page.get_by_role("button", name="Pause", exact=True).click()
    wait_until(lambda: lab.engine.status.state == "paused", 60, what="pause")


def _shown_generation(page) -> int:
    text = page.get_by_text(re.compile(r"generation\s+\d+\s*/\s*150")).first.inner_text()
    return int(re.search(r"generation\s+(\d+)", text).group(1))


def _moved_pixels(a: bytes, b: bytes) -> int:
    grey = [np.asarray(Image.open(io.BytesIO(p)).convert("L"), dtype=int) for p in (a, b)]
    return int((np.abs(grey[0] - grey[1]) > 30).sum())


def test_playback_shows_the_creature_moving(page, lab):
    # The frame rate it plays at is a measurement (docs/measure/lab_throughput.py), not a test.
    tab(page, "Playback")
    playing(lab, True)
    first = wait_until(lambda: (lambda p: p if beam_pixels(p) > 50 else None)(canvas_png(page)),
                       30, 0.5, "the creature on screen")
    frames = lab.lab.playback.playback.frames_shown
    wait_until(lambda: lab.lab.playback.playback.frames_shown > frames + 2 * TEST_FPS, 30,
               what="the playback clock to advance")
    png = wait_until(lambda: (lambda p: p if beam_pixels(p) > 50 and _moved_pixels(p, first) > 100
                              else None)(canvas_png(page)), 30, 0.5,
                     "the creature to move on screen")
    Path(ARTIFACTS / "lab-creature.png").write_bytes(png)
    playing(lab, False)
    page.screenshot(path=ARTIFACTS / "lab-playback.png")


def test_damage_breaks_the_shown_creature_and_a_bad_spec_is_refused(page, lab):
    tab(page, "Playback")
    box = page.locator('label:text-is("Damage")').first.locator(
        "xpath=ancestor::div[contains(@class, 'mantine-Flex-root')][1]//input")
    apply = page.get_by_role("button", name="Apply damage")
    box.fill("lost:1 , lost:2")
    apply.click()
    rec = wait_until(lambda: (lambda r: r if r is not None and r.config.body.damage ==
                              "lost:1,lost:2" else None)(lab.lab.playback.playback.recording),
                     60, what="a recording of the damaged creature")
    x = rec.frames[0, :, :, 0].mean(axis=1)  # every motor lost: the body only slumps
    assert abs(x[-1] - x[0]) < 2.0
    page.get_by_text("lost:1,lost:2").first.wait_for(timeout=30_000)  # the label says so
    assert lab.engine.snapshot().config.body.damage == ""  # playback only: the run is whole
    box.fill("dead:99")
    apply.click()
    page.get_by_text("Damage refused").first.wait_for(timeout=30_000)
    wait_until(lambda: box.input_value() == "lost:1,lost:2", 30, what="the spec to revert")
    box.fill("")
    apply.click()
    wait_until(lambda: lab.lab.playback.playback.recording.config.body.damage == "", 60,
               what="the whole creature again")


def in_view(camera, points: np.ndarray) -> np.ndarray:
    """Which points lie in the camera's view: its frustum from the position, look-at, up,
    vertical field of view and aspect the page last reported."""
    position, forward = np.asarray(camera.position), np.asarray(camera.look_at)
    forward = (forward - position) / np.linalg.norm(forward - position)
    right = np.cross(forward, camera.up_direction)
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    rel = points - position
    depth, x, y = rel @ forward, rel @ right, rel @ up
    reach = np.tan(camera.fov / 2) * depth
    return (depth > 0) & (np.abs(y) <= reach) & (np.abs(x) <= reach * camera.aspect)


def known_cameras(lab, count: int):
    """The cameras of ``count`` pages, once each has reported the initial camera (a page's
    first reports can come before it applied all of it: three.js's default position)."""
    initial = lab.server.initial_camera

    def cameras():
        out = [c.camera for c in lab.server.get_clients().values()]
        ready = len(out) >= count and all(
            c.update_timestamp > 0 and np.allclose(c.look_at, initial.look_at, atol=1e-3)
            and np.allclose(c.position, initial.position, atol=1e-3) for c in out)
        return out if ready else None
    return wait_until(cameras, 60, 0.2, f"{count} pages' cameras")


def test_the_camera_keeps_the_creature_in_view(page, lab, browser):
    """Over a long replay, for the page open all along and one opened mid-playback, the
    creature is in each camera's view and centred where it looks. Asked for the whole
    population and then, before the grid was shown, for one creature: the camera used to
    stop following then."""
    pb, scene = lab.lab.playback, lab.lab.scene
    tab(page, "Playback")
    pb.show_population()
    pb.show_mode.value, pb.length.value = "best so far", "120 s"  # as a page would
    pb.refresh()
    rec = wait_until(lambda: (lambda r: r if r is not None and not r.grid and r.seconds == 120
                              else None)(pb.playback.recording), 180, 0.2, "a 120 s replay")
    other = browser.new_page()
    try:
        other.goto(lab.url)
        cameras = known_cameras(lab, 2)
        walked = []
        for t in np.linspace(0.0, rec.seconds, 25):
            pb.playback.seek(float(t))  # draws that frame: the scene holds what pages get
            beams = np.asarray(scene.beams.batched_positions)
            shown = beams + scene.world.position
            walked.append(beams[:, 0].mean())
            for camera in cameras:
                assert in_view(camera, shown).all(), (t, camera.position, shown)
                off = shown.mean(axis=0) - camera.look_at
                assert abs(off[0]) < 3 and abs(off[2]) < 4, (t, off)
        # far enough that a camera not following would have been off by more
        assert max(abs(w - walked[0]) for w in walked) > 10, walked
    finally:
        other.close()
        pb.length.value = "20 s"
        pb.refresh()
        wait_until(lambda: pb.playback.recording.seconds == 20, 120, 0.2, "the 20 s replay")


def test_genome_download_replays_to_the_same_fitness(page, lab, tmp_path):
    tab(page, "Files")
    with page.expect_download(timeout=30_000) as info:
        page.get_by_role("button", name="Download best genome").click()
    path = tmp_path / "best.yaml"
    info.value.save_as(path)
    from creepture_lab.model.genome import SavedGenome

    saved = SavedGenome.from_yaml(path.read_text())
    proc = run_cli("replay", path, "--json")
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["fitness"] == saved.result["fitness"]


def test_files_tab_shows_how_far_the_shown_creature_spreads_under_jitter(page, lab):
    from creepture_lab import jitter_spread

    tab(page, "Files")
    before = lab.lab.playback.playback.recording
    page.get_by_role("button", name="Jitter the shown creature").click()
    text = page.get_by_text(re.compile(r"20 replays jittered by up to 1e-09: distance at 60 s"))
    text.wait_for(timeout=120_000)
    shown = text.inner_text()
    after = lab.lab.playback.playback.recording
    # what the page says is jitter_spread of the creature shown when it was clicked
    wants = {jitter_spread(r.genome, r.config)[0].describe() for r in (before, after)
             if r is not None}
    assert any(w.replace("distance at 60 s: ", "") in shown for w in wants), (shown, wants)
    page.screenshot(path=str(ARTIFACTS / "files-jitter.png"))


def test_history_and_config_downloads(page, lab, tmp_path):
    tab(page, "Files")
    with page.expect_download(timeout=30_000) as info:
        page.get_by_role("button", name="Download history CSV").click()
    info.value.save_as(tmp_path / "h.csv")
    rows = (tmp_path / "h.csv").read_text().splitlines()
    assert rows[0].startswith("generation,best_fitness,mean_fitness") and len(rows) > 3
    with page.expect_download(timeout=30_000) as info:
        page.get_by_role("button", name="Download config YAML").click()
    info.value.save_as(tmp_path / "c.yaml")
    from creepture_lab.model.config import LabConfig

    assert LabConfig.from_yaml((tmp_path / "c.yaml").read_text()).ga.mutation_rate == 0.2


def test_exported_html_plays_from_disk(page, lab, browser, tmp_path):
    tab(page, "Files")
    with page.expect_download(timeout=120_000) as info:
        page.get_by_role("button", name="Export playback HTML").click()
    path = tmp_path / "playback.html"
    info.value.save_as(path)
    assert path.stat().st_size > 200_000 and "creepture-overlay" in path.read_text()
    offline = browser.new_page()
    offline.goto(path.as_uri())
    canvas = offline.locator("div[data-camera-controls-version] canvas")
    canvas.wait_for(timeout=30_000)
    wait_until(lambda: beam_pixels(canvas_png(offline)) > 50, 45, 0.5,
               "the creature in the exported page")
    dismiss_webgl_notice(offline, timeout=2_000)
    # the page redraws the whole scene in software GL: on a loaded machine a frame can
    # take longer than the screenshot's default 30 s deadline
    offline.screenshot(path=ARTIFACTS / "export-from-file.png", timeout=120_000)
    offline.close()


def test_animation_download_is_a_gif_of_the_shown_creature(page, lab, tmp_path):
    rec = wait_until(lambda: lab.lab.playback.playback.recording, 120, what="a recording")
    tab(page, "Files")
    with page.expect_download(timeout=120_000) as info:
        page.get_by_role("button", name="Download animation (GIF)").click()
    assert info.value.suggested_filename == "creepture-gait.gif"
    path = tmp_path / "gait.gif"
    info.value.save_as(path)
    gif = Image.open(path)
    assert gif.format == "GIF" and gif.size == (480, 200)
    assert gif.n_frames == round(min(12.0, rec.seconds) * 15 / 2)  # 12 s at 2x, 15 frames/s
    # The creature is drawn: the beams' orange.
    beam = np.abs(np.asarray(gif.convert("RGB")).astype(int) - (240, 140, 40)).sum(axis=2)
    assert (beam < 40).sum() > 100


def test_a_new_tab_shows_the_current_run(lab, browser):
    other = browser.new_page()
    other.goto(lab.url)
    shown = other.get_by_text(re.compile(r"generation\s+\d+\s*/\s*150")).first
    shown.wait_for(timeout=60_000)
    generation = int(re.search(r"generation\s+(\d+)", shown.inner_text()).group(1))
    assert generation >= 4
    wait_until(lambda: colour_pixels(chart_png(other, "Fitness per generation"),
                                     (214, 118, 31)) > 150, 45, what="the best-fitness line")
    other.close()


def _record(name: str, value: float) -> None:
    path = ARTIFACTS / "lab-measurements.json"
    data = json.loads(path.read_text()) if path.exists() else {}
    data[name] = value
    path.write_text(json.dumps(data, indent=2))
