"""The lab's 3D view and Runs table without a browser: where the view puts the creature on
any ground, the sky, and the table's short settings column."""

from __future__ import annotations

import numpy as np
import pytest
import viser
from conftest import free_port

from creepture_lab.config import LabConfig
from creepture_lab.lab import place
from creepture_lab.lab.runs_table import Row, full, short, table
from creepture_lab.lab.scene import CAMERA_LOOK_AT, CreatureScene
from creepture_lab.physics import Layout, Terrain


@pytest.fixture(scope="module")
def server():
    s = viser.ViserServer(host="127.0.0.1", port=free_port(), verbose=False)
    yield s
    s.stop()


def at_rest(config: LabConfig, dx: float) -> np.ndarray:
    """The creature's starting pose moved ``dx`` along the ground (on it, whatever its
    height there): frames (1, bodies, 3)."""
    layout = Layout.of(config.body)
    terrain = Terrain.of(config.world, layout)
    x = np.array([p.x for p in layout.bodies]) + dx
    y = np.array([p.y for p in layout.bodies]) + terrain.height(x)
    return np.stack([x, y, np.zeros_like(x)], 1)[None]


@pytest.mark.parametrize("terrain", ("flat", "slope", "steps", "rough"))
def test_the_view_keeps_the_creature_where_the_camera_looks_on_any_ground(server, terrain):
    config = LabConfig().with_overrides({"world.terrain": terrain, "world.slope_angle": 10.0})
    scene = CreatureScene(server.scene, config)
    for dx in (0.0, 40.0, 250.0):  # 250 units up a 10 degree slope: 44 higher
        scene.pose(at_rest(config, dx))
        shown = np.asarray(scene.beams.batched_positions) + scene.world.position
        centre = shown.mean(axis=0)
        assert abs(centre[0] - CAMERA_LOOK_AT[0]) < 1.0, (terrain, dx, centre)
        assert abs(centre[2] - CAMERA_LOOK_AT[2]) < 4.0, (terrain, dx, centre)


def test_before_any_frame_the_creature_waits_at_the_start_in_view(server):
    scene = CreatureScene(server.scene, LabConfig())
    beams = np.asarray(scene.beams.batched_positions)
    assert np.ptp(beams[:, 0]) > 20  # laid out, not heaped at one point
    centre = (beams + scene.world.position).mean(axis=0)
    assert abs(centre[0] - CAMERA_LOOK_AT[0]) < 1.0


def test_ground_changes_with_the_terrain(server):
    rough = LabConfig().with_value("world.terrain", "rough")
    scene = CreatureScene(server.scene, rough)
    assert server.scene.get_handle_by_name("/world/unit-lines") is not None
    scene.set_creatures(LabConfig(), 1)  # back to flat: the grid's lines, not these
    assert server.scene.get_handle_by_name("/world/unit-lines") is None
    assert isinstance(server.scene.get_handle_by_name("/world/ground"), viser.GridHandle)


def test_a_grid_does_not_follow(server):
    config = LabConfig()
    scene = CreatureScene(server.scene, config)
    scene.set_creatures(config, 4, grid=True)
    scene.pose(np.repeat(at_rest(config, 30.0), 4, axis=0))
    assert np.allclose(scene.world.position, 0.0)


def test_the_sky_pales_to_the_horizon_colour_the_fog_has():
    sky = place.sky()
    assert sky.shape[2] == 3 and sky.dtype == np.uint8
    assert tuple(sky[0, 0]) == place.SKY_TOP
    assert tuple(sky[-1, 0]) == place.HORIZON  # the lower half: where the ground fades to


def test_the_settings_column_names_a_few_differences_from_the_defaults():
    config = LabConfig().with_overrides({"body.segments": 2, "body.engine": "box2d"})
    assert short(config) == "segments 2 · box2d"
    more = config.with_overrides({"ga.population": 16, "ga.elites": 4, "ga.seed": 4})
    assert short(more) == "segments 2 · box2d · +3"
    assert full(more) == ("body.segments 2, body.engine box2d, ga.population 16, "
                          "ga.elites 4, ga.seed 4")
    assert short(LabConfig()) == "defaults" and short(None) == "?"
    html = table([Row("by-evolve", "finished", "3/3", 16.3, 18.66, more)])
    # the short form in the cell, the whole list on hover and in the details under the table
    assert '">segments 2 · box2d · +3</td>' in html
    assert f'title="{full(more)}"' in html and f"<b>by-evolve</b>: {full(more)}" in html
    assert "white-space:nowrap" in html and "+3</td>" in html
