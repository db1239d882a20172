"""Teleoperation: commands from a GUI thread (MuJoCo's viewer keys, the web viewer's controls),
applied by the simulation loop between ticks.

A viewer's callbacks run on their own thread and only edit a :class:`Teleop` (under its lock);
the loop calls :meth:`Teleop.apply` once per tick, which hands the controller a new command, gait
or mode change only when something changed. Commands are clamped to the robot's envelope
(legato.locomotion.envelope) before they reach the controller, so no slider or key can ask for
what the controller would refuse.
"""
from __future__ import annotations

import sys
import threading

from legato.errors import LegatoError, UnknownNameError

__all__ = ["Teleop", "ACTIONS"]

#: Mode changes a viewer can ask for; "stand_up" also starts walking once the robot is up.
ACTIONS = ("stand_up", "damp", "passive", "stand_down")


class Teleop:
    """The command a viewer asks for: twist, body posture, step height, gait, mode changes."""

    #: One press of a teleop button or key (the web viewer's, MuJoCo's viewer's) [m/s, rad/s].
    STEPS = {"forward": {"vx": 0.05}, "back": {"vx": -0.05}, "left": {"vy": 0.05}, "right": {"vy": -0.05},
             "turn left": {"yaw_rate": 0.1}, "turn right": {"yaw_rate": -0.1}}

    def __init__(self, envelope: dict, vx: float = 0.0, vy: float = 0.0, yaw_rate: float = 0.0, gait: str = "trot"):
        self.envelope = envelope
        self._lock = threading.Lock()
        self.values = {"vx": 0.0, "vy": 0.0, "yaw_rate": 0.0, "roll": 0.0, "pitch": 0.0, "height": -1.0,
                       "step_height": -1.0}
        self.gait = gait
        self._pending_gait: str | None = None
        self._action: str | None = None
        self._changed = False
        self.set(vx=vx, vy=vy, yaw_rate=yaw_rate)
        #: What the loop applied last: (values, gait), for viewers that show it.
        self.applied = (dict(self.values), gait)
        self.on_applied = None  # called (on the loop's thread) with (values, gait) after each change

    def limits(self, name: str, gait: str | None = None) -> tuple[float, float]:
        """The range the envelope allows for a command value."""
        e = self.envelope
        g = e["gaits"].get(gait or self.gait) or next(iter(e["gaits"].values()))
        if name in ("vx", "vy"):
            return -g["speed"], g["speed"]
        if name == "yaw_rate":
            return -g["yaw_rate"], g["yaw_rate"]
        if name in ("roll", "pitch"):
            return -e["tilt"], e["tilt"]
        if name == "height":
            return e["height"]
        if name == "step_height":
            return 0.0, e["step_height"][1]
        raise UnknownNameError(f"unknown command value {name!r}")

    def _clamp(self, name: str, value: float) -> float:
        if name in ("height", "step_height") and value <= 0:
            return -1.0  # the profile's nominal value
        lo, hi = self.limits(name)
        return min(max(float(value), lo), hi)

    def set(self, **values) -> None:
        """Sets command values (vx, vy, yaw_rate [m/s, rad/s], roll, pitch [rad], height,
        step_height [m]; height or step height <= 0: the profile's); clamped to the envelope."""
        with self._lock:
            for name, value in values.items():
                if name not in self.values:
                    raise UnknownNameError(f"unknown command value {name!r}; known: {sorted(self.values)}")
                self.values[name] = self._clamp(name, value)
            self._changed = True

    def nudge(self, **deltas) -> None:
        """Adds to command values (the keys' and buttons' steps), clamped."""
        with self._lock:
            current = dict(self.values)
        nominal = {"height": self.envelope["nominal_height"], "step_height": self.envelope["step_height"][0]}
        self.set(**{k: (nominal[k] if k in nominal and current[k] <= 0 else current[k]) + d for k, d in deltas.items()})

    def touch(self) -> None:
        """Makes the next apply() hand the controller the whole command again."""
        with self._lock:
            self._changed = True

    def stop(self) -> None:
        self.set(vx=0.0, vy=0.0, yaw_rate=0.0)

    def set_gait(self, gait: str) -> None:
        if gait not in self.envelope["gaits"]:
            raise UnknownNameError(f"unknown gait {gait!r}; the profile's: {sorted(self.envelope['gaits'])}")
        with self._lock:
            self._pending_gait = gait
            self.gait = gait
            for name in ("vx", "vy", "yaw_rate"):  # the new gait's envelope
                self.values[name] = self._clamp(name, self.values[name])
            self._changed = True

    def request(self, action: str) -> None:
        if action not in ACTIONS:
            raise UnknownNameError(f"unknown action {action!r}; known: {list(ACTIONS)}")
        with self._lock:
            self._action = action
            self._changed = True

    def apply(self, ctrl) -> bool:
        """On the simulation loop's thread: hands the controller what changed. True if anything did."""
        if not self._changed:
            return False
        from legato.locomotion import command

        with self._lock:
            self._changed = False
            values, gait, action = dict(self.values), self._pending_gait, self._action
            self._pending_gait = self._action = None
        ctrl.set_command(command(values["vx"], values["vy"], values["yaw_rate"], values["roll"], values["pitch"],
                                 0.0, values["height"], values["step_height"]))
        if gait:
            ctrl.set_gait(gait)
        if action:
            try:
                getattr(ctrl, action)()
                if action == "stand_up":
                    ctrl.start_walking()
            except LegatoError as exc:  # e.g. stand_up while falling: said, and the run goes on
                print(f"legato: {exc}", file=sys.stderr)
        self.applied = (values, self.gait)
        if self.on_applied is not None:
            self.on_applied(values, self.gait)
        return True
