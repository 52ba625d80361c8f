"""The Runs tab's table: one line a run, readable at a glance in the narrow panel. Its
settings column names the few settings that differ from the defaults (the creature's
first), the whole list on hover and under the table."""

from __future__ import annotations

import html
from collections.abc import Sequence
from dataclasses import dataclass

from .. import LabConfig

SHOWN = 2                                  # settings named in the column; "+N" the rest
ORDER = ("body", "world", "fitness", "cpg", "ga")  # what changes the creature comes first
FIRST = ("body.segments", "body.engine", "world.terrain", "body.drive", "cpg.feedback")
DEFAULTS = LabConfig().to_dict()


@dataclass(frozen=True)
class Row:
    name: str
    status: str
    generations: str
    fitness: float
    distance: float
    config: LabConfig | None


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


CELL = "padding:1px 5px 1px 0;white-space:nowrap"
CLIP = CELL + ";max-width:7.5em;overflow:hidden;text-overflow:ellipsis"


def table(rows: Sequence[Row]) -> str:
    """An HTML table (one line a run: cells never wrap) and a details list under it."""
    if not rows:
        return "<p><em>No runs yet.</em></p>"
    right = CELL + ";text-align:right"
    head = "".join(f'<th style="{style}">{label}</th>' for label, style in (
        ("run", CELL), ("status", CELL), ("gen.", right), ("fitness", right),
        ("distance", right), ("settings", CELL)))
    body = []
    for r in rows:
        name, settings = html.escape(r.name), html.escape(full(r.config))
        body.append(
            f'<tr><td style="{CLIP}" title="{name}">{name}</td><td style="{CELL}">'
            f'{html.escape(r.status)}</td><td style="{right}">{r.generations}</td>'
            f'<td style="{right}">{r.fitness:.2f}</td><td style="{right}">{r.distance:.2f}'
            f'</td><td style="{CLIP}" title="{settings}">{html.escape(short(r.config))}</td>'
            '</tr>')
    details = "".join(f"<li><b>{html.escape(r.name)}</b>: {html.escape(full(r.config))}</li>"
                      for r in rows)
    return (f'<table style="width:100%;border-collapse:collapse;font-size:0.82em">'
            f'<thead><tr style="text-align:left;opacity:0.7">{head}</tr></thead>'
            f'<tbody>{"".join(body)}</tbody></table>'
            '<details style="font-size:0.82em;margin-top:4px"><summary>Settings that differ '
            f'from the defaults</summary><ul style="margin:2px 0;padding-left:18px">{details}'
            '</ul></details>')
