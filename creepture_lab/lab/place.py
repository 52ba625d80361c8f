"""The place the creatures crawl in: a sky, ground out to the horizon with a line every unit
of distance (darker every 10), and light.

Cheap to draw in software (the tests' SwiftShader, a laptop without a GPU): the sky is one
small gradient image behind everything, fog blends the far ground into it, no light casts
shadows (a shadow map is another pass over the scene every frame), and everything here is
sent once, never per frame. Flat ground is viser's grid shader (one quad, any extent); other
terrain is its profile extruded wide, with the unit lines drawn on it.
"""

from __future__ import annotations

import numpy as np
import viser

from .. import Terrain

SKY_TOP = (112, 162, 220)
HORIZON = (222, 230, 236)      # the fog's colour: the far ground fades into the sky
GROUND = (204, 194, 168)
GROUND_LIT = (150, 134, 100)   # the same sand under the lights (the grid's plane is unlit)
CELL_LINE = (188, 177, 150)
SECTION_LINE = (150, 137, 110)
FOG_NEAR, FOG_FAR = 80.0, 420.0
FADE = 320.0                   # the grid's lines (and plane) fade out by this distance
REACH = 600.0                  # how far (y) the extruded non-flat ground goes either side


def sky(height: int = 256) -> np.ndarray:
    """A (height, 2, 3) image: blue at the top, paling to the horizon colour at mid height,
    the horizon colour below, where the ground meets it under fog whatever the camera's
    tilt (the image is fixed to the screen)."""
    t = np.clip(np.linspace(0.0, 2.0, height), 0.0, 1.0) ** 0.8
    column = np.array(SKY_TOP) + (np.array(HORIZON) - np.array(SKY_TOP)) * t[:, None]
    return np.repeat(column[:, None, :], 2, axis=1).astype(np.uint8)


def fog(scene: viser.SceneApi, distance: float | None = None) -> None:
    """Fog for a camera this far from what it looks at (None: the lanes' camera), so what
    it looks at stays clear and the far ground still fades."""
    near, far = (FOG_NEAR, FOG_FAR) if distance is None else (distance, 5 * distance)
    scene.configure_fog(near, far, color=HORIZON)


def light(scene: viser.SceneApi) -> None:
    """Sky, fog and lights, set once for a scene."""
    scene.set_background_image(sky(), format="png")
    fog(scene)
    scene.configure_default_lights(enabled=True, cast_shadow=False)
    scene.add_light_hemisphere("/sky", sky_color=(200, 220, 255), ground_color=(120, 105, 80),
                               intensity=0.6)
    scene.add_light_directional("/sun", color=(255, 248, 235), intensity=1.4,
                                cast_shadow=False, wxyz=_sun(), position=(0.0, 0.0, 40.0))


def ground(scene: viser.SceneApi, terrain: Terrain, x_from: float, x_to: float,
           band: tuple[float, float]) -> None:
    """The ground under ``/world`` (so it slides with the view): a grid plane when flat;
    else the profile from ``x_from`` to ``x_to`` extruded wide, with a line across the lanes'
    ``band`` (y from, to) at every unit of x."""
    if terrain.flat:
        scene.remove_by_name("/world/unit-lines")  # left by a terrain shown before
        scene.add_grid("/world/ground", infinite_grid=True, plane="xy", cell_size=1.0,
                       cell_color=CELL_LINE, cell_thickness=1.0, section_size=10.0,
                       section_color=SECTION_LINE, section_thickness=1.0,
                       plane_color=GROUND, plane_opacity=1.0, fade_distance=FADE,
                       fade_strength=1.0, shadow_opacity=0.0)
        return
    inside = (terrain.xs > x_from) & (terrain.xs < x_to)  # risers: two points at one x
    ends = terrain.height(np.array([x_from, x_to]))
    x = np.concatenate([[x_from], terrain.xs[inside], [x_to]])
    z = np.concatenate([ends[:1], terrain.ys[inside], ends[1:]])
    n = len(x)
    vertices = np.stack([np.repeat(x, 2), np.tile([-REACH, REACH], n), np.repeat(z, 2)], 1)
    k = np.arange(n - 1)[:, None] * 2
    faces = np.concatenate([k + [0, 2, 1], k + [1, 2, 3]])
    scene.add_mesh_simple("/world/ground", vertices.astype(np.float32),
                          faces.astype(np.uint32), color=GROUND_LIT, side="double",
                          flat_shading=True, cast_shadow=False, receive_shadow=False)
    marks = np.arange(np.ceil(x_from), np.floor(x_to) + 1)
    h = terrain.height(marks) + 0.03
    points = np.stack([np.stack([marks, np.full_like(marks, band[0]), h], 1),
                       np.stack([marks, np.full_like(marks, band[1]), h], 1)], 1)
    # darker than the grid's: drawn on lit ground, and thinner where they converge
    colours = np.where((marks % 10 == 0)[:, None, None], (105, 93, 72), SECTION_LINE)
    scene.add_line_segments("/world/unit-lines", points.astype(np.float32),
                            np.broadcast_to(colours, points.shape).astype(np.uint8),
                            thickness=1.0, thickness_units="screen")


def _sun() -> tuple[float, float, float, float]:
    """A light from above, in front and to the left, tilted about 40 degrees."""
    q = np.array([0.93, 0.25, -0.2, 0.15])
    q = q / np.linalg.norm(q)
    return float(q[0]), float(q[1]), float(q[2]), float(q[3])
