"""Timed command sequences: what the user asks the robot to do, point by point.

A command file lists timed points (seconds after the walk start); each sets only the keys it
names. TOML (``[[command]]`` tables) or JSON (a list of objects). Unknown keys are an error.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import tomllib

from legato.errors import InvalidParameterError, UnknownNameError
from legato.locomotion import command as make_command

__all__ = ["COMMAND_KEYS", "CommandPoint", "CommandSchedule", "load_commands"]

#: The numeric command fields, in the order of the run log's `command` array.
COMMAND_KEYS = ("vx", "vy", "yaw_rate", "roll", "pitch", "yaw", "height", "step_height")


@dataclasses.dataclass
class CommandPoint:
    """From time `t` on (seconds after the walk start), the fields that are not None apply."""

    t: float
    vx: float | None = None
    vy: float | None = None
    yaw_rate: float | None = None
    roll: float | None = None
    pitch: float | None = None
    yaw: float | None = None
    height: float | None = None
    step_height: float | None = None
    gait: str | None = None
    cycle_time: float | None = None
    duty_factor: float | None = None
    walk: bool | None = None
    stand_down: bool = False


class CommandSchedule:
    """A timed command sequence. Each point changes only the fields it sets."""

    def __init__(self, points: list[CommandPoint] | None = None):
        self.points = sorted(points or [], key=lambda p: p.t)
        for p in self.points:
            if not math.isfinite(p.t):
                raise InvalidParameterError(f"command time must be finite, got {p.t}")
        self.reset()

    def reset(self) -> None:
        self._next = 0
        self.state = {k: 0.0 for k in COMMAND_KEYS}
        self.state["height"] = -1.0
        self.state["step_height"] = -1.0

    @classmethod
    def constant(cls, gait: str = "trot", **values) -> CommandSchedule:
        return cls([CommandPoint(t=0.0, gait=gait, walk=True, **values)])

    def next_time(self) -> float:
        return self.points[self._next].t if self._next < len(self.points) else math.inf

    def apply_due(self, ctrl, t: float) -> bool:
        """Applies the points with time <= t to the controller; True if any was applied."""
        applied = False
        while self._next < len(self.points) and self.points[self._next].t <= t + 1e-12:
            p = self.points[self._next]
            self._next += 1
            applied = True
            for k in COMMAND_KEYS:
                v = getattr(p, k)
                if v is not None:
                    self.state[k] = float(v)
            s = self.state
            ctrl.set_command(make_command(s["vx"], s["vy"], s["yaw_rate"], s["roll"], s["pitch"], s["yaw"],
                                          s["height"], s["step_height"]))
            if p.gait is not None:
                ctrl.set_gait(p.gait)
            if p.cycle_time is not None or p.duty_factor is not None:
                g = ctrl.gait
                ctrl.set_gait_timing(p.cycle_time or g.cycle_time, p.duty_factor or g.duty_factor)
            if p.walk is True:
                ctrl.start_walking()
            elif p.walk is False:
                ctrl.stop_walking()
            if p.stand_down:
                ctrl.stand_down()
        return applied


def load_commands(path: str | Path) -> CommandSchedule:
    """A command file: TOML (``[[command]]`` tables) or JSON (a list of objects), each with a time
    ``t`` [s after the walk start] and any of vx, vy, yaw_rate, roll, pitch, yaw, height,
    step_height, gait, cycle_time, duty_factor, walk, stand_down."""
    path = Path(path)
    text = path.read_text()
    if path.suffix == ".json":
        entries = json.loads(text)
    else:
        entries = tomllib.loads(text).get("command", [])
    fields = {f.name for f in dataclasses.fields(CommandPoint)}
    points = []
    for i, e in enumerate(entries):
        unknown = set(e) - fields
        if unknown:
            raise UnknownNameError(f"{path.name}: command {i} has unknown keys {sorted(unknown)}; "
                                   f"known keys are {sorted(fields)}")
        if "t" not in e:
            raise InvalidParameterError(f"{path.name}: command {i} has no time 't'")
        points.append(CommandPoint(**e))
    return CommandSchedule(points)
