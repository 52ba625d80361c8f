"""Damage to the body (``body.damage``): what a broken module does to its joints.

A damage spec is a comma-separated list, joints and segments counted from 1 (joint 2k-1 is
segment k's left joint, 2k its right; segment 1 is the tail):

- ``dead:J``     joint J's motor gives no torque: the joint swings freely within its limits;
- ``stuck:J``    joint J is seized at its starting angle (0), its motor off;
  ``stuck:J@A``  seized at A degrees (within the joint limit);
- ``lost:S``     segment S has lost its motors: both its joints are dead.

The CPGs still run (the controller does not know); only the body changes. An undamaged body
(the empty spec) is built exactly as before.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..errors import ConfigError

KINDS = ("dead", "stuck", "lost")
_ITEM = re.compile(r"(dead|stuck|lost):(\d+)(?:@([-+]?\d+(?:\.\d+)?))?")


@dataclass(frozen=True)
class Damage:
    kind: str            # dead | stuck | lost
    index: int           # the joint (dead, stuck) or segment (lost), from 1
    angle: float = 0.0   # stuck: the seized angle, degrees

    def __str__(self) -> str:
        at = f"@{self.angle:g}" if self.kind == "stuck" and self.angle else ""
        return f"{self.kind}:{self.index}{at}"


@dataclass(frozen=True)
class JointSetting:
    """What joint i's motor and limit are built with."""

    torque: float        # the motor's maximum torque
    lower: float         # the limit, radians
    upper: float


def parse(spec: str) -> tuple[Damage, ...]:
    """The damages of a spec, in order; a malformed item is one ConfigError."""
    out = []
    for item in (s.strip() for s in spec.split(",")):
        if not item:
            continue
        m = _ITEM.fullmatch(item)
        if not m or (m.group(3) is not None and m.group(1) != "stuck"):
            raise ConfigError(f"body.damage: cannot read {item!r} (items are dead:J, stuck:J, "
                              "stuck:J@DEGREES or lost:S, comma-separated)")
        out.append(Damage(m.group(1), int(m.group(2)), float(m.group(3) or 0.0)))
    return tuple(out)


def normalise(value: object) -> str:
    """A spec from YAML (a string, or a list of items) as its canonical string."""
    if isinstance(value, (list, tuple)):
        if not all(isinstance(v, str) for v in value):
            raise ConfigError("body.damage must be a list of items such as dead:3")
        value = ",".join(value)
    if not isinstance(value, str) or len(value) > 1000:
        raise ConfigError(f"body.damage must be a string such as 'dead:3,stuck:5@30'; got "
                          f"{value!r}"[:200])
    return ",".join(str(d) for d in parse(value))


def check(spec: str, segments: int, joint_limit: float) -> None:
    """Every index within the body, every stuck angle within the joint limit."""
    for d in parse(spec):
        top = segments if d.kind == "lost" else 2 * segments
        if not 1 <= d.index <= top:
            what = "segment" if d.kind == "lost" else "joint"
            raise ConfigError(f"body.damage: {d}: no {what} {d.index} on a {segments}-segment "
                              f"body ({what}s 1 to {top})")
        if abs(d.angle) > joint_limit:
            raise ConfigError(f"body.damage: {d}: the angle must be within the joint limit "
                              f"(+-{joint_limit:g} degrees)")


def joint_settings(spec: str, segments: int, motor_torque: float,
                   joint_limit: float) -> list[JointSetting]:
    """Each joint's motor torque and limits (joint i = CPG i, from 0) under the damage."""
    limit = math.radians(joint_limit)
    settings = [JointSetting(motor_torque, -limit, limit) for _ in range(2 * segments)]
    for d in parse(spec):
        if d.kind == "lost":
            joints = [2 * d.index - 2, 2 * d.index - 1]
        else:
            joints = [d.index - 1]
        for j in joints:
            if d.kind == "stuck":
                a = math.radians(d.angle)
                settings[j] = JointSetting(0.0, a, a)
            else:
                settings[j] = JointSetting(0.0, settings[j].lower, settings[j].upper)
    return settings
