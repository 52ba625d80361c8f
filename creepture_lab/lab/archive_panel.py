"""The Archive tab: a map-elites run's map of gaits.

The map is a heatmap over the grid's two behaviour descriptors, each filled cell coloured by
its elite's fitness, empty cells blank; hovering a cell shows its numbers. Clicking a cell
plays its gait; shift-clicking a second puts it beside the first, to compare. Below, the
coverage and QD score over the generations.

viser 1.1's HTML element has no events of its own, so a cell's click writes "I,J" into the
Cell field (or, with shift, Compare with) as a user typing would, and that field's update
plays the cell; either field can also be typed in. The map is read from the run directory's
archive.npz (``Repertoire``), which the run writes after every generation: the panel
observes the run, it never reaches into the search.
"""

from __future__ import annotations

import html
import re
import threading
from typing import Any

import numpy as np
import viser
import viser.uplot as up

from .. import (
    Attempt,
    ConfigError,
    CreeptureError,
    Evaluation,
    GenerationStats,
    LabConfig,
    LabRunner,
    Repertoire,
    recover,
)
from .commit import committed
from .common import PADDING, Notify, axis, generation_scale, guarded, scale
from .playback_panel import PlaybackPanel

CELL = re.compile(r"\s*(\d+)\s*,\s*(\d+)\s*")
SIZE = 300          # the map's side in px
NO_MAP = ("_No map: this run is a GA run. A map of gaits fills in a map-elites run: choose "
          "**search** map-elites in Settings (or `serve --config` a config with "
          "`search: {algorithm: map-elites}`), then Reset._")
EMPTY_YET = "_The map fills in as the run evaluates its first generation: press Start._"
# the Cell fields' inputs, found from their labels as the tests find them; the native setter
# and an input event are what React's onChange hears from a user typing
_WRITE = ("(function(label, v){{var l=[].find.call(document.querySelectorAll('label'),"
          "function(e){{return e.textContent===label}});if(!l)return;"
          "var i=l.closest('.mantine-Flex-root').querySelector('input');"
          "Object.getOwnPropertyDescriptor(HTMLInputElement.prototype,'value').set.call(i,v);"
          "i.dispatchEvent(new Event('input',{{bubbles:true}}));"
          "i.form&&i.form.requestSubmit()}})"
          "(event.shiftKey?'Compare with':'Cell','{cell}')")


def viridis(t: np.ndarray) -> np.ndarray:
    """A perceptual colour ramp (dark blue to yellow), (n,) in [0, 1] -> (n, 3) bytes."""
    stops = np.array([(68, 1, 84), (59, 82, 139), (33, 145, 140), (94, 201, 98),
                      (253, 231, 37)], dtype=float)
    x = np.clip(t, 0.0, 1.0) * (len(stops) - 1)
    k = np.minimum(x.astype(int), len(stops) - 2)
    f = (x - k)[:, None]
    return np.rint(stops[k] * (1 - f) + stops[k + 1] * f).astype(np.uint8)


def heatmap_svg(rep: Repertoire) -> str:
    """The map as SVG: I along x (left to right), J along y (bottom to top)."""
    nx, ny = rep.dims
    w, h = SIZE / nx, SIZE / ny
    lo, hi = (float(rep.fitness.min()), float(rep.fitness.max())) if len(rep) else (0.0, 1.0)
    rgb = viridis((rep.fitness - lo) / (hi - lo) if hi > lo else np.ones(len(rep)))
    left, top = 44, 8
    # a viewBox and a width of 100 %: the map scales to the panel's width
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {SIZE + left + 8} '
             f'{SIZE + top + 40}" width="100%" style="font: 11px sans-serif; display: block">',
             f'<rect x="{left}" y="{top}" width="{SIZE}" height="{SIZE}" fill="#fff" '
             'stroke="#ccc"/>']
    for k in range(nx + 1):  # the grid, so empty cells read as cells
        parts.append(f'<line x1="{left + k * w:.1f}" y1="{top}" x2="{left + k * w:.1f}" '
                     f'y2="{top + SIZE}" stroke="#eee"/>')
    for k in range(ny + 1):
        parts.append(f'<line x1="{left}" y1="{top + k * h:.1f}" x2="{left + SIZE}" '
                     f'y2="{top + k * h:.1f}" stroke="#eee"/>')
    for row, (i, j) in enumerate(rep.cells.tolist()):
        d = rep.cell_descriptors((i, j))
        tip = (f"cell {i},{j}: fitness {rep.fitness[row]:.2f}, distance "
               f"{rep.distance[row]:.2f}, found in generation {rep.found[row]}\n"
               + ", ".join(f"{k} {v:.3f}" for k, v in d.items()))
        r, g, b = rgb[row]
        parts.append(
            f'<rect class="cell" data-cell="{i},{j}" x="{left + i * w:.1f}" '
            f'y="{top + (ny - 1 - j) * h:.1f}" width="{w:.1f}" height="{h:.1f}" '
            f'fill="rgb({r},{g},{b})" stroke="#fff" stroke-width="0.5" style="cursor:pointer"'
            f' onclick="{html.escape(_WRITE.format(cell=f"{i},{j}"))}">'
            f'<title>{html.escape(tip)}</title></rect>')
    x_name, y_name = (html.escape(a) for a in rep.axes)
    parts += [f'<text x="{left}" y="{top + SIZE + 14}">0</text>',
              f'<text x="{left + SIZE}" y="{top + SIZE + 14}" text-anchor="end">1</text>',
              f'<text x="{left + SIZE / 2}" y="{top + SIZE + 14}" text-anchor="middle">'
              f'{x_name} (I) &#8594;</text>',
              f'<text x="{left - 6}" y="{top + SIZE}" text-anchor="end">0</text>',
              f'<text x="{left - 6}" y="{top + 10}" text-anchor="end">1</text>',
              f'<text transform="translate({left - 10},{top + SIZE / 2}) rotate(-90)" '
              f'text-anchor="middle">{y_name} (J) &#8594;</text>',
              f'<text x="{left}" y="{top + SIZE + 32}">fitness {lo:.1f}</text>',
              f'<text x="{left + SIZE}" y="{top + SIZE + 32}" text-anchor="end">'
              f'{hi:.1f}</text>']
    ramp = viridis(np.linspace(0, 1, 24))
    step = (SIZE - 140) / len(ramp)
    parts += [f'<rect x="{left + 70 + k * step:.1f}" y="{top + SIZE + 23}" width="{step + 0.5:.1f}"'
              f' height="10" fill="rgb({r},{g},{b})"/>' for k, (r, g, b) in enumerate(ramp)]
    parts.append("</svg>")
    return "".join(parts)


def parse_cell(text: str) -> tuple[int, int] | None:
    m = CELL.fullmatch(text)
    return (int(m.group(1)), int(m.group(2))) if m else None


class ArchivePanel:
    def __init__(self, gui: viser.GuiApi, engine: LabRunner, playback: PlaybackPanel,
                 notify: Notify) -> None:
        self.engine, self.playback, self._notify = engine, playback, notify
        self.repertoire: Repertoire | None = None
        self.summary = gui.add_markdown(NO_MAP)
        self.map = gui.add_html("")
        self._cells = {"Cell": "", "Compare with": ""}  # the cells played (committed)
        self.cell = self._cell_field(gui, "Cell", "I,J: the cell to play (click the map, or "
                                     "type, then Enter); a shift-click fills Compare with")
        self.compare = self._cell_field(gui, "Compare with", "I,J: a second cell, played "
                                        "beside the first (empty: the first alone)")
        self.damage = gui.add_text(
            "Damage to adapt to", "", hint="Break the body, then Adapt: dead:J, "
            "stuck:J[@DEG], lost:S, comma-separated, from 1. Adapt searches this map for a "
            "gait that still works (map-guided trial and error, at most 20 trials), playing "
            "each trial.")
        guarded(self.damage, lambda v: isinstance(v, str) and len(v) <= 200, notify,
                lambda e: None)  # used by Adapt, not at every keystroke
        gui.add_button("Adapt to the damage", icon=viser.Icon.BANDAGE).on_click(
            lambda e: self._adapt(e.client))
        self.trials = gui.add_markdown("")
        self._adapting = threading.Lock()
        self.progress_plot = gui.add_uplot(
            (np.zeros(0), np.zeros(0), np.zeros(0)),
            (up.Series(label="generation"),
             up.Series(label="coverage", stroke="#2f9e44", width=2),
             up.Series(label="QD score", stroke="#ae3ec9", width=1.5, scale="q")),
            title="Coverage and QD score", height=200, padding=PADDING,
            scales={"x": generation_scale(np.zeros(0)),
                    "y": up.Scale(auto=False, range=(0.0, 1.0)), "q": scale()},
            axes=(axis("generation", size=40), axis("coverage"), axis("QD score", "q", side=1)))
        self.refresh()

    # --- the map -----------------------------------------------------------------------
    def refresh(self) -> None:
        snap = self.engine.snapshot()
        if snap.config.search.algorithm != "map-elites" or snap.run is None:
            self.repertoire = None
            self.summary.content, self.map.content = NO_MAP, ""
            self._show_progress(())
            return
        try:
            rep = Repertoire.load(snap.run)
        except CreeptureError:
            self.repertoire = None
            self.summary.content, self.map.content = EMPTY_YET, ""
            self._show_progress(snap.history)
            return
        self.repertoire = rep
        i, j = rep.best_cell()
        total = rep.dims[0] * rep.dims[1]
        self.summary.content = (
            f"**{len(rep)} of {total}** cells filled ({100 * rep.coverage:.0f} %) · QD score "
            f"**{rep.qd_score:.1f}** · best **{rep.fitness.max():.2f}** in cell {i},{j} · "
            f"generation {rep.generation}  \nClick a cell to play its gait; shift-click a "
            "second to compare. Hover for a cell's numbers.")
        self.map.content = heatmap_svg(rep)
        self._show_progress(snap.history)

    def _show_progress(self, history: tuple[GenerationStats, ...] | tuple[()]) -> None:
        gen = np.array([r.generation for r in history], dtype=float)
        cov = np.array([r.coverage for r in history], dtype=float)
        qd = np.array([r.qd_score for r in history], dtype=float)
        scales = {"x": generation_scale(gen), "y": up.Scale(auto=False, range=(0.0, 1.0)),
                  "q": scale(qd)}
        if scales != self.progress_plot.scales:
            self.progress_plot.scales = scales
        self.progress_plot.data = (gen, cov, qd)

    # --- playing cells -----------------------------------------------------------------
    def _cell_field(self, gui: viser.GuiApi, label: str, hint: str) -> Any:
        def apply(draft: Any, client: viser.ClientHandle | None) -> None:
            self._cells[label] = self._checked_cell(label, draft)
            self._play(client)

        return committed(gui, lambda: gui.add_text(label, "", hint=hint), label, apply,
                         lambda: self._cells[label], self._notify).handle

    def _checked_cell(self, label: str, draft: Any) -> str:
        """A cell typed or clicked, as 'I,J', or '' (none); a ConfigError if it is not one
        of this map's."""
        text = draft.strip() if isinstance(draft, str) and len(draft) <= 20 else None
        if text is None:
            raise ConfigError(f"{label}: not a cell I,J")
        if not text:
            return ""
        cell = parse_cell(text)
        if cell is None:
            raise ConfigError(f"{label}: {text!r} is not a cell I,J")
        if self.repertoire is not None:
            try:
                self.repertoire.row(cell)
            except CreeptureError as exc:
                raise ConfigError(str(exc)) from None
        return f"{cell[0]},{cell[1]}"

    def _play(self, client: viser.ClientHandle | None) -> None:
        rep = self.repertoire
        if rep is None:
            self._notify(client, "No map yet", "This run has no archive to play from.")
            return
        cells = [c for c in (parse_cell(t) for t in self._cells.values() if t)
                 if c is not None]
        if not cells:
            return
        items = [(rep.genome(c), rep.config, f"cell {c[0]},{c[1]}  "
                  f"{rep.fitness[rep.row(c)]:.1f}") for c in cells]
        self.playback.show_genomes(items)

    # --- recovery ----------------------------------------------------------------------
    def _adapt(self, client: viser.ClientHandle | None) -> None:
        rep = self.repertoire
        if rep is None:
            self._notify(client, "No map yet", "Adapt searches a map-elites run's map.")
            return
        try:
            damaged = rep.config.with_value("body.damage", self.damage.value)
        except CreeptureError as exc:
            self._notify(client, "Damage refused", str(exc))
            return
        if not damaged.body.damage:
            self._notify(client, "No damage", "Name the damage first, e.g. dead:3.")
            return
        if not self._adapting.acquire(blocking=False):
            self._notify(client, "Adapting already", "One search at a time.")
            return
        threading.Thread(target=self._search, args=(rep, damaged), daemon=True,
                         name="creepture-adapt").start()

    def _search(self, rep: Repertoire, damaged: LabConfig) -> None:
        spec = damaged.body.damage
        lines = [f"**Adapting to {spec}** ({len(rep)} gaits in the map):"]
        self.trials.content = "  \n".join(lines)

        def shown(trial: Attempt, ev: Evaluation) -> None:
            i, j = (int(v) for v in rep.cells[trial.cell])
            lines.append(f"trial {len(lines)}: cell {i},{j}: fitness {trial.fitness:.2f} "
                         f"(predicted {trial.predicted:.2f})")
            self.trials.content = "  \n".join(lines)
            self.playback.show_genomes([(rep.genome((i, j)), damaged,
                                         f"trial {len(lines) - 1}: cell {i},{j} · {spec}")])

        try:
            found = recover(rep, spec, on_trial=shown)
            i, j = (int(v) for v in rep.cells[found.search.best.cell])
            lines.append(f"**found cell {i},{j}** after {found.search.count} trials "
                         f"({found.search.reason}): fitness {found.search.best.fitness:.2f}, "
                         f"distance {found.best.distance:.2f} on the damaged body (whole: "
                         f"{rep.fitness[found.search.best.cell]:.2f})")
            self.trials.content = "  \n".join(lines)
            self.playback.show_genomes([(rep.genome((i, j)), damaged,
                                         f"found: cell {i},{j} · {spec}")])
        except CreeptureError as exc:
            self.trials.content = f"Adapt stopped: {exc}"
        finally:
            self._adapting.release()

    def on_event(self, event: str, payload: Any) -> None:
        if event in ("generation", "reset"):
            self.refresh()
