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

from legato._checks import check_number, from_dict
from legato.errors import InvalidParameterError, UnknownNameError
from legato.locomotion import command as make_command

__all__ = ["COMMAND_KEYS", "CommandPoint", "CommandSchedule", "load_commands"]

#: The numeric command fields, in the order of the run log's `command` array.
COMMAND_KEYS = ("vx", "vy", "yaw_rate", "roll", "pitch", "yaw", "height", "step_height")


#: Fields of a command point that are numbers [m/s, rad/s, rad, m, s]; `walk` and `stand_down`
#: are booleans, `gait` a name.
_NUMBERS = (*COMMAND_KEYS, "t", "cycle_time", "duty_factor")
_BOOLS = ("walk", "stand_down")


@dataclasses.dataclass
class CommandPoint:
    """From time `t` on (seconds after the walk start), the fields that are not None apply.
    Checked when made: numbers finite, `cycle_time` > 0, `duty_factor` in (0, 1), `walk` and
    `stand_down` booleans, `gait` a string (its name is checked against the controller's gaits
    before a run, with the command ranges: CommandSchedule.validate)."""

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

    def __post_init__(self):
        for name in _NUMBERS:
            v = getattr(self, name)
            if v is None:
                continue
            check_number(v, f"command at t = {self.t!r}: {name}")
        for name in _BOOLS:
            v = getattr(self, name)
            if v is not None and not isinstance(v, bool):
                raise InvalidParameterError(f"command at t = {self.t!r}: {name} must be true or false, got {v!r}")
        if self.gait is not None and not isinstance(self.gait, str):
            raise InvalidParameterError(f"command at t = {self.t!r}: gait must be a name, got {self.gait!r}")
        if self.cycle_time is not None and not self.cycle_time > 0:
            raise InvalidParameterError(f"command at t = {self.t!r}: cycle_time must be > 0 s, got {self.cycle_time!r}")
        if self.duty_factor is not None and not 0 < self.duty_factor < 1:
            raise InvalidParameterError(f"command at t = {self.t!r}: duty_factor must be in (0, 1), got {self.duty_factor!r}")

    @classmethod
    def from_dict(cls, entry, where: str = "command") -> CommandPoint:
        """A point from a mapping (a command file's or a scenario's entry), every key checked."""
        return from_dict(cls, entry, where, required=("t",))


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
        self.state = self._initial_state()

    @classmethod
    def constant(cls, gait: str = "trot", **values) -> CommandSchedule:
        return cls([CommandPoint(t=0.0, gait=gait, walk=True, **values)])

    def validate(self, ctrl) -> None:
        """Checks every point against the controller before a run: the gait names, the command
        in force after each point (roll, pitch and step height within the controller's limits)
        and the gait timings. Raises what the run would have raised half-way."""
        state = dict(self._initial_state())
        names = [g.name for g in ctrl.gaits]
        for p in self.points:
            for k in COMMAND_KEYS:
                if getattr(p, k) is not None:
                    state[k] = float(getattr(p, k))
            try:
                _command(state).validate(ctrl.parameters)
            except InvalidParameterError as exc:
                raise InvalidParameterError(f"command at t = {p.t}: {exc}") from None
            if p.gait is not None and p.gait not in names:
                raise UnknownNameError(f"command at t = {p.t}: unknown gait {p.gait!r}; gaits are: {', '.join(names)}")

    @staticmethod
    def _initial_state() -> dict:
        state = {k: 0.0 for k in COMMAND_KEYS}
        state["height"] = -1.0
        state["step_height"] = -1.0
        return state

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
            ctrl.set_command(_command(self.state))
            if p.gait is not None:
                ctrl.set_gait(p.gait)
            if p.cycle_time is not None or p.duty_factor is not None:
                g = ctrl.gait
                ctrl.set_gait_timing(g.cycle_time if p.cycle_time is None else p.cycle_time,
                                     g.duty_factor if p.duty_factor is None else p.duty_factor)
            if p.walk is True:
                ctrl.start_walking()
            elif p.walk is False:
                ctrl.stop_walking()
            if p.stand_down:
                ctrl.stand_down()
        return applied


def _command(s: dict):
    return make_command(s["vx"], s["vy"], s["yaw_rate"], s["roll"], s["pitch"], s["yaw"], s["height"], s["step_height"])


def load_commands(path: str | Path) -> CommandSchedule:
    """A command file: TOML (``[[command]]`` tables) or JSON (a list of objects), each with a time
    ``t`` [s after the walk start] and any of vx, vy, yaw_rate, roll, pitch, yaw, height,
    step_height, gait, cycle_time, duty_factor, walk, stand_down."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise InvalidParameterError(f"cannot read the command file {str(path)!r}: {exc.strerror}") from None
    try:
        if path.suffix == ".json":
            entries = json.loads(text)
        else:
            data = tomllib.loads(text)
            unknown = set(data) - {"command"}
            if unknown:
                raise UnknownNameError(f"{path.name}: unknown tables or keys {sorted(unknown)}; a command file "
                                       "holds [[command]] tables")
            entries = data.get("command", [])
    except (json.JSONDecodeError, tomllib.TOMLDecodeError) as exc:
        raise InvalidParameterError(f"{path.name} is not valid {'JSON' if path.suffix == '.json' else 'TOML'}: {exc}") from None
    if not isinstance(entries, list):
        raise InvalidParameterError(f"{path.name}: expected a list of commands, got {type(entries).__name__}")
    if not entries:
        raise InvalidParameterError(f"{path.name} holds no command (TOML: [[command]] tables; JSON: a list of objects)")
    return CommandSchedule([CommandPoint.from_dict(e, f"{path.name}: command {i}") for i, e in enumerate(entries)])
