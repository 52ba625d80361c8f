"""The lab's 3D view and Runs table without a browser: where the view puts the creature on
any ground, the sky, a picked member's frame, the CPG network's numbers, and the table's
short settings column."""

from __future__ import annotations

import re

import numpy as np
import pytest
import viser
from conftest import free_port

from creepture_lab.lab import place
from creepture_lab.lab.gait import network_svg
from creepture_lab.lab.runs_table import Row, full, short, table
from creepture_lab.lab.scene import CAMERA_LOOK_AT, PICKED_COLOUR, CreatureScene, lane_box
from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome
from creepture_lab.model.physics import Layout, Terrain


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


def test_a_picked_member_of_a_grid_is_framed_in_its_lane_and_lightened(server):
    config = LabConfig().with_value("body.segments", 2)
    scene = CreatureScene(server.scene, config)
    scene.set_creatures(config, 12, grid=True, elites=3)
    base = [np.asarray(scene.beams.batched_colors).copy(),
            np.asarray(scene.circles.batched_colors).copy()]
    for index in (5, 9):  # a second pick moves the frame
        scene.pick(index)
        frame = server.scene.get_handle_by_name("/world/picked")
        assert isinstance(frame, viser.LineSegmentsHandle)
        points = np.asarray(frame.points).reshape(-1, 3)
        lane, dx = scene.placement.lane_y[index], scene.placement.dx[index]
        assert abs(points[:, 1].min() - (lane - 3.6)) < 1e-4, points[:, 1].min()
        assert abs(points[:, 1].max() - (lane + 3.6)) < 1e-4  # this lane, not its neighbours'
        assert points[:, 0].min() < dx - 9 and points[:, 0].max() > dx + 14  # label to head
        beams = np.asarray(scene.beams.batched_colors)
        assert np.all(beams[index * 2:index * 2 + 2] == PICKED_COLOUR)  # 2 beams each
        assert np.array_equal(np.delete(beams, [index * 2, index * 2 + 1], 0),
                              np.delete(base[0], [index * 2, index * 2 + 1], 0))
        circles = np.asarray(scene.circles.batched_colors)
        mine = slice(index * 4, index * 4 + 4)  # 4 circles each: lighter, the others as were
        assert np.all(circles[mine].astype(int).sum(1) > base[1][mine].astype(int).sum(1) + 200)
        assert np.array_equal(np.delete(circles, np.r_[mine], 0),
                              np.delete(base[1], np.r_[mine], 0))
    scene.pick(None)
    assert server.scene.get_handle_by_name("/world/picked") is None
    assert np.array_equal(scene.beams.batched_colors, base[0])
    assert np.array_equal(scene.circles.batched_colors, base[1])
    scene.pick(3)
    scene.set_creatures(config, 1)  # lanes: nothing to frame
    assert scene.picked is None and server.scene.get_handle_by_name("/world/picked") is None
    scene.pick(0)
    assert server.scene.get_handle_by_name("/world/picked") is None


@pytest.mark.parametrize("terrain", ("flat", "steps"))
def test_a_frame_lies_on_the_ground_whatever_its_shape(terrain):
    config = LabConfig().with_value("world.terrain", terrain)
    ground = Terrain.of(config.world, Layout.of(config.body))
    seg = lane_box((10.0, 70.0), (0.0, 7.0), ground, 6.0)
    assert seg.shape[1:] == (2, 3)
    under = ground.height(seg[..., 0].ravel()).reshape(seg.shape[:2])
    above = seg[..., 2] - under
    on, top = np.abs(above - 0.08) < 1e-3, np.abs(above - 6.08) < 1e-3
    assert np.all(on | top) and on.any() and top.any()  # just on the ground, or as high
    assert on.sum() == top.sum()  # every edge below has its twin above (posts: one each)


def test_the_network_numbers_joints_from_one_as_damage_does():
    svg = network_svg(Genome.random(2, np.random.default_rng(1)))
    numbers = [int(n) for n in re.findall(r'text-anchor="middle">(\d+)</text>', svg)]
    assert numbers == [1, 2, 3, 4]
    assert "joints 2k-1: left, 2k: right" in svg


def test_following_again_while_paused_brings_the_creature_back_at_once(server):
    from creepture_lab.lab.playback import Playback, record

    config = LabConfig().with_value("body.segments", 2)
    scene = CreatureScene(server.scene, config)
    rec = record([(Genome.random(2, np.random.default_rng(3)), config, "one")], 5.0)
    clock = Playback(scene, lambda t, r: None)  # not started: only what the page asks for
    clock.playing = False
    clock.show(rec)
    clock.follow = False
    clock.seek(4.0)
    assert np.allclose(scene.world.position, 0.0)
    clock.follow = True  # no tick follows while paused: this alone must re-centre
    centre = (np.asarray(scene.beams.batched_positions) + scene.world.position).mean(axis=0)
    assert abs(centre[0] - CAMERA_LOOK_AT[0]) < 1.0, centre
