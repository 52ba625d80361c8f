"""The Population tab: the whole current generation in the 3D view, one member in detail
(framed in the grid, the camera goes to it), steering by hand (favourites carried into the
next generation as elites), and a member's ancestry: its line back through the
generations, each ancestor's fitness and where its genes came from."""

from __future__ import annotations

import threading
from typing import Any

import numpy as np
import viser
import viser.uplot as up

from .. import Ancestor, ConfigError, LabRunner, Population
from .common import PADDING, Notify, axis, generation_scale, put, scale
from .playback_panel import SHOW_MODES, PlaybackPanel
from .scene import CreatureScene

NONE = "-"


def member_label(pop: Population, rank: int) -> str:
    star = " (elite)" if rank < pop.elites else ""
    return f"#{rank + 1}{star}  {pop.fitness[rank]:.2f}"


def describe(pop: Population, rank: int) -> str:
    lin = pop.lineage
    if lin.carried[rank]:
        how = "carried unchanged as " + ("a favourite" if lin.favourite[rank] else "an elite") \
            + f" (was #{lin.parent[rank] + 1})"
    elif lin.parent[rank] < 0:
        how = "fresh random genes" + (f", crossed with elite #{lin.partner[rank] + 1}"
                                      if lin.partner[rank] >= 0 else "")
    else:
        how = (f"bred from #{lin.parent[rank] + 1}, {100 * lin.from_partner[rank]:.0f} % of "
               f"its genes from elite #{lin.partner[rank] + 1}, {lin.mutations[rank]} mutated")
    return (f"**#{rank + 1} of generation {pop.generation}**: fitness {pop.fitness[rank]:.3f}, "
            f"distance {pop.distance[rank]:.2f}  \n{how}")


def ancestry_table(line: list[Ancestor], rows: int = 12) -> str:
    out = ["| generation | rank | fitness | came from |", "|---:|---:|---:|---|"]
    for a in line[:rows]:
        if a.carried:
            source = "carried (favourite)" if a.favourite else "carried (elite)"
        elif a.parent < 0:
            source = "random genes"
        else:
            source = f"#{a.parent + 1} + elite #{a.partner + 1}: {100 * a.from_partner:.0f} % " \
                     f"theirs, {a.mutations} mut."
        out.append(f"| {a.generation} | {a.rank + 1} | {a.fitness:.2f} | {source} |")
    if len(line) > rows:
        out.append(f"| ... | | | {len(line) - rows} generations more |")
    return "\n".join(out)


class PopulationPanel:
    def __init__(self, gui: viser.GuiApi, scene: CreatureScene, engine: LabRunner,
                 playback: PlaybackPanel, notify: Notify) -> None:
        self.engine, self.scene, self.playback, self._notify = engine, scene, playback, notify
        self._lock = threading.Lock()
        self._pop: Population | None = None
        gui.add_button("Show the whole population", hint="Every member of the current "
                       "generation in a grid, coloured by rank, elites with gold circles"
                       ).on_click(lambda _: playback.show_population())
        self.member = gui.add_dropdown("Member", (NONE,), initial_value=NONE,
                                       hint="Choose one: framed in the whole population's "
                                       "grid, the camera goes to it")
        self.details = gui.add_markdown("_No generation yet: press Start in the Run tab._")
        gui.add_button("Show it in the playback").on_click(self._show_member)
        self.mark = gui.add_button("Mark as favourite", hint="Favourites pass to the next "
                                   "generation as elites and breed, whatever their fitness "
                                   "(pause first, so the generation stays)")
        self.mark.on_click(self._toggle_favourite)
        gui.add_button("Clear favourites").on_click(self._clear)
        self.favourites_md = gui.add_markdown("Favourites: none")
        self.ancestry_plot = gui.add_uplot(
            (np.zeros(0), np.zeros(0)),
            (up.Series(label="generation"),
             up.Series(label="ancestor's fitness", stroke="#d6761f", width=2)),
            title="Ancestry: the chosen member's line (the best if none)", height=200,
            padding=PADDING,
            scales={"x": generation_scale(np.zeros(0)), "y": scale()},
            axes=(axis("generation", size=40), axis("fitness")), visible=False)
        self.ancestry_md = gui.add_markdown("")
        self.member.on_update(self._chosen)
        playback.on_recording.append(lambda _: self._frame())  # a new grid drops the frame
        snap = engine.snapshot()
        if snap.population is not None:
            self.on_population(snap.population)

    # --- the generation ------------------------------------------------------------------
    def on_population(self, pop: Population) -> None:
        with self._lock:
            self._pop = pop
            options = (NONE, *(member_label(pop, r) for r in range(len(pop.fitness))))
            keep = self.member.value if self.member.value in options else NONE
            self.member.options = options
            if self.member.value != keep:
                put(self.member, keep)
        self._frame()
        self._show_favourites(self.engine.snapshot().favourites)
        self._show_details()

    def _rank(self) -> int | None:
        pop, value = self._pop, self.member.value
        if pop is None or value == NONE:
            return None
        options = list(self.member.options)
        if value not in options:
            return None
        return options.index(value) - 1

    def _chosen(self, event: viser.GuiEvent) -> None:
        if event.client_id is None:
            return
        if self.member.value not in self.member.options:
            self._notify(event.client, "Value refused", f"Member: {self.member.value!r}")
            put(self.member, NONE)
            return
        rank = self._rank()
        self._frame()
        self._show_details()
        if rank is not None and event.client is not None and \
                self.playback.show_mode.value == SHOW_MODES[3] and rank < self.scene.count:
            where, look = self.scene.close_view(rank)  # this client's camera only
            event.client.camera.position = where  # then look_at: keeps the new position
            event.client.camera.look_at = look

    def _frame(self) -> None:
        """Frame the chosen member in the grid (the scene ignores it when no grid shows)."""
        self.scene.pick(self._rank())

    def _show_details(self) -> None:
        pop, rank = self._pop, self._rank()
        if pop is None:
            return
        shown = 0 if rank is None else rank
        self.details.content = describe(pop, shown) if rank is not None else \
            f"Generation {pop.generation}: {len(pop.fitness)} members, {pop.elites} elites. " \
            "Choose one above."
        line = self.engine.ancestry(shown)
        if line:
            x = np.array([a.generation for a in line][::-1], dtype=float)
            y = np.array([a.fitness for a in line][::-1], dtype=float)
            y = np.where(np.isfinite(y), y, np.nan)
            scales = {"x": generation_scale(x), "y": scale(y)}
            if scales != self.ancestry_plot.scales:
                self.ancestry_plot.scales = scales
            self.ancestry_plot.data = (x, y)
        self.ancestry_plot.visible = bool(line)
        self.ancestry_md.content = ancestry_table(line) if line else ""

    # --- actions -------------------------------------------------------------------------
    def _show_member(self, event: viser.GuiEvent) -> None:
        pop, rank = self._pop, self._rank()
        if pop is None or rank is None:
            self._notify(event.client, "No member chosen", "Choose a member first.")
            return
        self.playback.show_genome(pop.genome(rank), self.engine.snapshot().config,
                                  f"#{rank + 1} of generation {pop.generation}")

    def _toggle_favourite(self, event: viser.GuiEvent) -> None:
        pop, rank = self._pop, self._rank()
        if pop is None or rank is None:
            self._notify(event.client, "No member chosen", "Choose a member first.")
            return
        chosen = set(self.engine.snapshot().favourites)
        chosen ^= {rank}
        self._favour(event, pop, sorted(chosen))

    def _clear(self, event: viser.GuiEvent) -> None:
        if self._pop is not None:
            self._favour(event, self._pop, [])

    def _favour(self, event: viser.GuiEvent, pop: Population, ranks: list[int]) -> None:
        try:
            self.engine.favour(pop.generation, ranks)
        except ConfigError as exc:
            self._notify(event.client, "Favourites refused", str(exc))

    def _show_favourites(self, ranks: Any) -> None:
        ranks = tuple(ranks)
        self.favourites_md.content = "Favourites for the next generation: " + (
            ", ".join(f"#{r + 1}" for r in ranks) if ranks else "none")

    def on_event(self, event: str, payload: Any) -> None:
        if event == "population":
            self.on_population(payload)
        elif event == "favourites":
            self._show_favourites(payload)
        elif event == "reset":
            with self._lock:
                self._pop = None
                self.member.options = (NONE,)
                put(self.member, NONE)
            self._frame()
            self.details.content = "_No generation yet._"
            self.ancestry_md.content = ""
            self.ancestry_plot.visible = False
