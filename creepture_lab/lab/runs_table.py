"""The Runs tab's table, readable at a glance in the narrow panel: a line of numbers a run,
and under it the few settings that differ from the defaults (the creature's first), the
whole list on hover and in a details list under the table."""

from __future__ import annotations

import html
from collections.abc import Sequence
from dataclasses import dataclass

from .. import Change, LabConfig

SHOWN = 2                                  # settings named in the column; "+N" the rest
ORDER = ("body", "world", "fitness", "cpg", "ga")  # what changes the creature comes first
FIRST = ("body.segments", "body.engine", "world.terrain", "body.drive", "cpg.feedback")
DEFAULTS = LabConfig().to_dict()


@dataclass(frozen=True)
class Row:
    """A run's line: ``fitness`` and ``distance`` are its best genome's (best.yaml), one
    creature; None before its first generation."""

    name: str
    status: str
    generations: str
    fitness: float | None
    distance: float | None
    config: LabConfig | None
    stretches: int = 1   # stretches of settings (1: never changed)


def changes(config: LabConfig) -> list[tuple[str, object]]:
    """(key, value) for each setting that differs from the defaults: FIRST, then in ORDER."""
    a = config.to_dict()
    diff = [(f"{s}.{k}", a[s][k]) for s in ORDER for k in a[s] if a[s][k] != DEFAULTS[s][k]]
    return sorted(diff, key=lambda kv: FIRST.index(kv[0]) if kv[0] in FIRST else len(FIRST))


def short(config: LabConfig | None, most: int = SHOWN) -> str:
    """E.g. 'segments 4 · box2d · +3': a name's last part and its value, or a word value
    (an engine, a terrain) alone."""
    if config is None:
        return "?"
    diff = changes(config)
    if not diff:
        return "defaults"
    words = [v if isinstance(v, str) and v else f"{k.split('.')[-1].replace('_', ' ')} "
             f"{_value(v)}" for k, v in diff[:most]]
    return " · ".join(words + ([f"+{len(diff) - most}"] if len(diff) > most else []))


def full(config: LabConfig | None) -> str:
    if config is None:
        return "no readable config.yaml"
    return ", ".join(f"{k} {_value(v)}" for k, v in changes(config)) or "the defaults"


def _value(v: object) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


def _number(x: float | None) -> str:
    return "–" if x is None else f"{x:.2f}"


def change_list(changes: Sequence[Change]) -> str:
    """A run's changes of settings in order: generation, setting, old -> new, from where."""
    if not changes:
        return ('<div style="padding:0 12px 8px;font-size:0.85em;opacity:0.7">'
                "<em>Its settings never changed.</em></div>")
    rows = "".join(
        f'<tr><td style="{RIGHT}">{c.generation}</td>'
        f'<td style="{CELL}">{html.escape(c.key)}</td>'
        f'<td style="{CELL}">{html.escape(_value(c.old))} → {html.escape(_value(c.new))}</td>'
        f'<td style="{CELL};opacity:0.7">{html.escape(c.source)}</td></tr>' for c in changes)
    return ('<div style="padding:0 12px 8px;font-size:0.85em"><b>Changes of settings</b>'
            '<table style="width:100%;border-collapse:collapse">'
            '<thead><tr style="text-align:left;opacity:0.7"><th>from gen.</th><th>setting</th>'
            f'<th>old → new</th><th>by</th></tr></thead><tbody>{rows}</tbody></table></div>')


CELL = "padding:1px 6px 0 0;white-space:nowrap"
RIGHT = CELL + ";text-align:right"
CLIP = CELL + ";max-width:8em;overflow:hidden;text-overflow:ellipsis"
SETTINGS = ("padding:0 0 3px 8px;white-space:nowrap;overflow:hidden;text-overflow:ellipsis;"
            "max-width:1px;opacity:0.7")  # max-width: the cell takes the row's, no more


def _stretches(r: Row) -> str:
    changed = r.stretches - 1
    return "" if changed < 1 else f" · {changed} change{'s' if changed > 1 else ''} of settings"


def table(rows: Sequence[Row]) -> str:
    """An HTML table, two lines a run that never wrap (its numbers; then its settings,
    shortened) and a details list under it; padded as viser pads markdown."""
    if not rows:
        return '<div style="padding:0 12px 10px"><em>No runs yet.</em></div>'
    head = "".join(f'<th style="{style}">{label}</th>' for label, style in (
        ("run", CELL), ("status", CELL), ("gen.", RIGHT), ("fitness", RIGHT),
        ("distance", RIGHT)))
    body = []
    for r in rows:
        name, settings = html.escape(r.name), html.escape(full(r.config))
        body.append(
            f'<tr style="border-top:1px solid rgba(128,128,128,0.25)">'
            f'<td style="{CLIP}" title="{name}">{name}</td>'
            f'<td style="{CELL}">{html.escape(r.status)}</td>'
            f'<td style="{RIGHT}">{r.generations}</td>'
            f'<td style="{RIGHT}">{_number(r.fitness)}</td>'
            f'<td style="{RIGHT}">{_number(r.distance)}</td></tr>'
            f'<tr><td colspan="5" style="{SETTINGS}" title="{settings}">'
            f'{html.escape(short(r.config))}{_stretches(r)}</td></tr>')
    details = "".join(f"<li><b>{html.escape(r.name)}</b>: {html.escape(full(r.config))}</li>"
                      for r in rows)
    return ('<div style="padding:0 12px 10px;font-size:0.85em">'
            '<table style="width:100%;border-collapse:collapse">'
            f'<thead><tr style="text-align:left;opacity:0.7">{head}</tr></thead>'
            f'<tbody>{"".join(body)}</tbody></table>'
            '<details data-keep="runs-settings" style="margin-top:4px"><summary>Settings that '
            'differ from the defaults'
            f'</summary><ul style="margin:2px 0;padding-left:18px">{details}</ul></details>'
            '</div>')
