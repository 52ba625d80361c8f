"""creepture-lab render and cl.render / cl.render_gif: a gait as an animated GIF."""

from __future__ import annotations

import io
import os
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT, assert_clean_error, main_cli
from PIL import Image

import creepture_lab as cl
from creepture_lab.cli import main as cli

RUN = ROOT / "docs" / "results" / "pymunk-paper" / "segments-2" / "run-1"
BEST = RUN / "best.yaml"  # a 2-segment gait that travels 10 to 20 in its first 8 s
START = np.array([214, 52, 40])   # the start tick and the red distance line
BEAM = np.array([240, 140, 40])


def frames(gif: bytes | os.PathLike[str]) -> list[np.ndarray]:
    im = Image.open(io.BytesIO(gif) if isinstance(gif, bytes) else gif)
    assert im.format == "GIF"
    out = []
    for k in range(im.n_frames):
        im.seek(k)
        out.append(np.asarray(im.convert("RGB")).astype(int))
    return out


def pixels(frame: np.ndarray, rgb: np.ndarray, tol: int = 40) -> np.ndarray:
    return np.abs(frame - rgb).sum(axis=2) < tol


@pytest.mark.parametrize("engine", ["pymunk", "box2d"])
def test_a_gif_of_the_frames_asked_for_in_which_the_creature_travels(engine, tmp_path):
    saved = cl.load_genome(BEST)
    config = saved.config.with_value("body.engine", engine)
    out = cl.render(saved.genome, config, tmp_path / "gait.gif", seconds=8.0, fps=5.0,
                    speed=4.0, width=240, height=100)
    shown = frames(out)
    assert len(shown) == 8 * 5 / 4  # seconds x fps / speed
    assert shown[0].shape == (100, 240, 3)
    for f in shown:  # the camera keeps the creature in view, near the middle
        columns = np.flatnonzero(pixels(f, BEAM).any(axis=0))
        assert len(columns) > 10 and 40 < columns.mean() < 200
    # The red line along the ground grows with the distance travelled (10 to 20 here, some
    # 7 pixels a unit); at the start it is only the start tick and its label.
    distance = cl.simulate([saved.genome], config, times=(7.0,))[0].distances[7.0]
    assert distance > 5
    grown = pixels(shown[-1], START).sum() - pixels(shown[0], START).sum()
    assert grown > 4 * distance  # a line at least a pixel thick, at least 4 pixels a unit


def test_drawing_given_poses_is_drawing_the_simulation(tmp_path):
    """The lab's path (poses it recorded) and the command's (simulated here) agree."""
    saved = cl.load_genome(BEST)
    poses = cl.simulate([saved.genome], saved.config, record=True)[0].frames
    options = {"seconds": 2.0, "fps": 4.0, "width": 96, "height": 64}
    given = cl.render_gif(saved.genome, saved.config, poses=poses.astype(np.float32), **options)
    simulated = cl.render(saved.genome, saved.config, tmp_path / "a.gif", **options)
    assert given == simulated.read_bytes()
    with pytest.raises(cl.ConfigError, match="poses must be"):
        cl.render_gif(saved.genome, saved.config, poses=poses[:, :3], **options)


def test_the_command_renders_a_run_directory(capsys, tmp_path):
    assert cli.main(["render", str(RUN), "--out", str(tmp_path / "g.gif"), "--seconds", "1",
                     "--fps", "12", "--width", "120", "--height", "64"]) == 0
    assert capsys.readouterr().out.startswith(f"wrote {tmp_path / 'g.gif'} (")
    assert len(frames(tmp_path / "g.gif")) == 12  # seconds x fps


def _wrong_size(tmp_path):
    path = tmp_path / "wrong.yaml"
    path.write_text(BEST.read_text().replace("segments: 2", "segments: 3", 1))
    return path


def _malformed(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("weights: [1, 2\n")
    return path


@pytest.mark.parametrize(("args", "fragment"), [
    (lambda t: [t / "nothing.yaml"], "cannot read genome file"),
    (lambda t: [t], "cannot read genome file"),  # a directory without best.yaml
    (lambda t: [_malformed(t)], "not valid YAML"),
    (lambda t: [_wrong_size(t)], "weights must be a list of 6 rows"),
    (lambda t: [BEST, "--seconds", "0"], "seconds must be in (0, 600]"),
    (lambda t: [BEST, "--fps", "-5"], "fps must be in [1, 50]"),
    (lambda t: [BEST, "--speed", "nan"], "speed must be in (0, 100]"),
    (lambda t: [BEST, "--width", "8"], "width must be in [64, 1920]"),
    (lambda t: [BEST, "--fps", "fast"], "invalid float value"),
    (lambda t: [BEST, "--out", t / "gait.png"], "one of .gif, .mp4, .webm"),
    (lambda t: [BEST, "--out", t / "no" / "gait.gif"], "no such directory"),
], ids=["missing", "directory", "malformed", "wrong-size", "seconds-0", "fps-negative",
        "speed-nan", "width", "fps-text", "suffix", "out-dir"])
def test_bad_input_is_one_line(args, fragment, tmp_path, capsys):
    argv = ["render", *map(str, args(tmp_path))]
    if "--out" not in argv:
        argv += ["--out", str(tmp_path / "gait.gif")]
    proc = main_cli(*argv)
    code, err = proc.returncode, proc.stderr
    assert code == 2 and err.count("\n") == 1 and err.startswith("error: "), err
    assert fragment in err and not list(tmp_path.glob("*.gif"))


def test_a_missing_engine_or_video_library_says_what_to_install(tmp_path):
    site = tmp_path / "site"
    for package in ("Box2D", "imageio_ffmpeg"):
        (site / package).mkdir(parents=True)
        (site / package / "__init__.py").write_text(f"raise ImportError('no {package}')\n")
    env = {**os.environ, "PYTHONPATH": str(site)}
    for extra, args in (("box2d", ["--engine", "box2d", "--out", tmp_path / "a.gif"]),
                        ("video", ["--out", tmp_path / "a.mp4"])):
        proc = subprocess.run([sys.executable, "-m", "creepture_lab", "render", BEST, *args],
                              capture_output=True, text=True, env=env, timeout=120, cwd=ROOT)
        assert_clean_error(proc, f"pip install 'creepture-lab[{extra}]'")
    assert not list(tmp_path.glob("a.*"))


def test_a_video_when_the_video_extra_is_installed(tmp_path):
    ffmpeg = pytest.importorskip("imageio_ffmpeg")
    out = cl.render(cl.load_genome(BEST).genome, cl.load_genome(BEST).config,
                    tmp_path / "gait.mp4", seconds=1.0, fps=10.0, width=97, height=64)
    reader = ffmpeg.read_frames(str(out))
    meta = next(reader)
    assert meta["size"] == (98, 64) and sum(1 for _ in reader) == 10
