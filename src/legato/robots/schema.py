"""The robot profile's schema: every key, its type, unit and default, and which part reads it.

A profile is a TOML file (docs/profiles.md documents it, from these tables):

* top-level keys (:data:`TOP_KEYS`): the URDF, the feet and joints, the postures, limits;
* ``[locomotion]``: any field of :class:`legato.LocomotionParameters` (the controller);
* ``[gains]``: the postural and trunk gains (:data:`GAIN_KEYS`, LocomotionParameters fields too);
* ``[gaits.NAME]``: one table per gait (:data:`GAIT_KEYS`);
* ``[simulation]``: the simulated robot and floor (:data:`SIMULATION_KEYS`); ``armature`` is
  physical and also goes into the controller's model.

:func:`validate` checks a parsed profile against the tables: an unknown key is an error that
names the closest known key, a value of the wrong type an error that names the type expected.
"""
from __future__ import annotations

import dataclasses
import difflib

import numpy as np

from legato._core import LocomotionParameters
from legato.errors import ModelError, UnknownNameError

__all__ = ["Key", "TOP_KEYS", "SIMULATION_KEYS", "GAIT_KEYS", "GAIN_KEYS", "TABLES", "validate",
           "locomotion_fields", "closest"]


@dataclasses.dataclass(frozen=True)
class Key:
    name: str
    kind: str          #: "str", "number", "names", "numbers", "number|numbers", "table"
    unit: str
    default: object    #: None: required (or no default)
    read_by: str       #: "controller", "simulation", "both", "loader"
    doc: str
    required: bool = False


TOP_KEYS = (
    Key("name", "str", "", None, "loader", "the robot's name (logs, summaries)", True),
    Key("urdf_package", "str", "", None, "loader",
        "folder of example-robot-data's robots the URDF is in; without it, urdf_path is relative to the profile file"),
    Key("urdf_path", "str", "", None, "loader", "the URDF, in urdf_package or relative to the profile file", True),
    Key("feet", "names", "", None, "both",
        "the foot frames, in the order LF, RF, LH, RH (checked against the hips' positions)", True),
    Key("joints", "names", "", None, "loader", "every actuated joint; the postures follow this order", True),
    Key("nominal_posture", "numbers", "rad", None, "controller",
        "standing posture: the postural task's reference and the virtual footholds (Fig. 6)", True),
    Key("rest_posture", "numbers", "rad", "the start posture", "both",
        "lying posture, legs folded: a run's start and the stand-down target"),
    Key("joint_acceleration_limit", "number", "rad/s^2", 500.0, "controller", "q-ddot bound (Table 2)"),
    Key("friction", "number", "", 0.8, "controller",
        "friction coefficient of the controller's cones (Eq. 10); the floor's is [simulation] friction"),
    Key("torque_limit", "number|numbers", "N m", "the URDF's effort limits", "both",
        "replaces the URDF's effort limits (one value for every joint, or one per joint in `joints` order)"),
    Key("locomotion", "table", "", {}, "controller", "LocomotionParameters fields"),
    Key("gains", "table", "", {}, "controller", "postural and trunk gains (Sec. 5)"),
    Key("gaits", "table", "", {"trot": {}, "crawl": {}}, "controller", "one [gaits.NAME] table per gait"),
    Key("simulation", "table", "", {}, "simulation", "the simulated robot and floor"),
)

SIMULATION_KEYS = (
    Key("armature", "number|numbers", "kg m^2", 0.0, "both",
        "rotor inertia reflected at each joint: MuJoCo's joint armature and the controller's mass matrix"),
    Key("friction", "number", "", 0.8, "simulation", "the floor's and the feet's friction coefficient (Sec. 5)"),
    Key("foot_radius", "number", "m", 0.02, "simulation", "foot sphere where the URDF has none at a foot"),
    Key("limb_radius", "number", "m", 0.03, "simulation", "capsules that replace the links' collision meshes"),
)

GAIT_KEYS = (
    Key("cycle_time", "number", "s", "trot 1.0, crawl 1.6", "controller", "T, one gait cycle"),
    Key("duty_factor", "number", "", "trot 0.6, crawl 0.8", "controller", "stance fraction of a cycle"),
    Key("liftoff_phase", "numbers", "", "trot, crawl: Fig. 4", "controller",
        "one lift-off phase in [0, 1) per foot, feet order; required for a gait other than trot and crawl"),
    Key("max_speed", "number", "m/s", "unlimited", "controller", "commands are scaled down to this speed in this gait"),
    Key("fast_speed", "number", "m/s", "0 (fixed timing)", "controller",
        "speed-adapted timing: at this speed (|v| + |yaw rate| r_hip) and above, fast_cycle_time and fast_duty_factor"),
    Key("fast_from_speed", "number", "m/s", 0.0, "controller",
        "speed-adapted timing: from this speed the timing goes linearly to the fast one"),
    Key("fast_cycle_time", "number", "s", "-", "controller", "speed-adapted timing: T at fast_speed"),
    Key("fast_duty_factor", "number", "", "-", "controller", "speed-adapted timing: df at fast_speed"),
)

GAIN_KEYS = (
    Key("stance_kp", "number", "1/s^2", 500.0, "controller", "postural task Kp in stance (Sec. 5)"),
    Key("stance_kd", "number", "1/s", 20.0, "controller", "postural task Kd in stance"),
    Key("swing_kp", "number", "N m/rad", 300.0, "controller", "swing joint impedance Kp (Appendix A)"),
    Key("swing_kd", "numbers", "N m s/rad", [8.0, 12.0, 5.0], "controller", "swing joint impedance Kd, per leg joint (HAA, HFE, KFE)"),
    Key("orientation_kp", "number", "1/s^2", 1000.0, "controller", "trunk orientation task Kp"),
    Key("orientation_kd", "number", "1/s", 100.0, "controller", "trunk orientation task Kd"),
)

#: Keys that profiles of Legato 0.4 put elsewhere.
MOVED = {"armature": "[simulation] armature", "base_height": "[locomotion] nominal_height"}

TABLES = {"": TOP_KEYS, "simulation": SIMULATION_KEYS, "gaits.NAME": GAIT_KEYS, "gains": GAIN_KEYS}


def locomotion_fields() -> dict:
    """LocomotionParameters' fields and their defaults (what [locomotion] accepts)."""
    p = LocomotionParameters()
    names = [n for n in dir(p) if not n.startswith("_") and not callable(getattr(p, n))]
    return {n: getattr(p, n) for n in names}


def closest(name: str, known) -> str:
    """' (did you mean X?)' for the closest known name, or ''."""
    match = difflib.get_close_matches(name, list(known), n=1, cutoff=0.6)
    return f" (did you mean {match[0]!r}?)" if match else ""


def _unknown(where: str, keys, known) -> None:
    unknown = [k for k in keys if k not in known]
    if unknown:
        hints = "; ".join(f"{k!r}{closest(k, known)}" for k in unknown)
        raise UnknownNameError(f"{where}: unknown key {hints}; known keys are {sorted(known)}")


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _check_kind(where: str, key: Key, v) -> None:
    ok = {
        "str": lambda: isinstance(v, str),
        "number": lambda: _is_number(v),
        "names": lambda: isinstance(v, list) and bool(v) and all(isinstance(x, str) for x in v),
        "numbers": lambda: isinstance(v, list) and bool(v) and all(_is_number(x) for x in v),
        "number|numbers": lambda: _is_number(v) or (isinstance(v, list) and bool(v) and all(_is_number(x) for x in v)),
        "table": lambda: isinstance(v, dict),
    }[key.kind]()
    if not ok:
        expected = {"str": "a string", "number": "a number", "names": "a non-empty list of names",
                    "numbers": "a non-empty list of numbers", "number|numbers": "a number or a list of numbers",
                    "table": "a table"}[key.kind]
        raise ModelError(f"{where}: {key.name} must be {expected}, got {v!r}")
    if key.kind in ("number", "number|numbers", "numbers"):
        arr = np.atleast_1d(np.asarray(v, dtype=float))
        if not np.all(np.isfinite(arr)):
            raise ModelError(f"{where}: {key.name} must be finite, got {v!r}")


def _check_table(where: str, data: dict, keys) -> None:
    known = {k.name: k for k in keys}
    for name in data:
        if name in MOVED and name not in known:
            raise UnknownNameError(f"{where}: {name!r} is no longer read here; it belongs in {MOVED[name]}")
    _unknown(where, data, known)
    for name, v in data.items():
        _check_kind(where, known[name], v)


def _check_locomotion(where: str, data: dict) -> None:
    fields = locomotion_fields()
    for name in data:
        if name in MOVED:
            raise UnknownNameError(f"{where}: {name!r} is no controller parameter; it belongs in {MOVED[name]}")
    _unknown(where, data, fields)
    for name, v in data.items():
        default = fields[name]
        if isinstance(default, bool):
            good = isinstance(v, bool)
            expected = "true or false"
        elif isinstance(default, int):
            good = isinstance(v, int) and not isinstance(v, bool)
            expected = "an integer"
        elif isinstance(default, float):
            good = _is_number(v) and np.isfinite(v)
            expected = "a finite number"
        else:  # vectors
            size = np.asarray(default).size
            good = isinstance(v, list) and all(_is_number(x) for x in v) and (size == 0 or len(v) == size)
            expected = f"a list of {size} numbers" if size else "a list of numbers"
        if not good:
            raise ModelError(f"{where}: {name} must be {expected} (default {_show(default)}), got {v!r}")


def _show(v) -> str:
    return str(np.asarray(v).tolist()) if isinstance(v, np.ndarray) else repr(v)


def validate(data: dict, where: str) -> None:
    """Checks a parsed profile against the schema; raises UnknownNameError or ModelError."""
    _check_table(where, data, TOP_KEYS)
    missing = [k.name for k in TOP_KEYS if k.required and k.name not in data]
    if missing:
        raise ModelError(f"{where}: missing {missing} (required keys: {[k.name for k in TOP_KEYS if k.required]})")
    for key in ("feet", "joints"):
        if len(set(data[key])) != len(data[key]):
            raise ModelError(f"{where}: {key} names a frame twice: {data[key]!r}")
    n = len(data["joints"])
    for key in ("nominal_posture", "rest_posture"):
        if key in data and len(data[key]) != n:
            raise ModelError(f"{where}: {key} must have {n} entries (one per joint), got {len(data[key])}")
    for key in ("torque_limit",):
        if isinstance(data.get(key), list) and len(data[key]) != n:
            raise ModelError(f"{where}: {key} must be one number or {n} (one per joint), got {len(data[key])}")
    _check_locomotion(f"{where}, [locomotion]", data.get("locomotion", {}))
    _check_table(f"{where}, [gains]", data.get("gains", {}), GAIN_KEYS)
    gains = data.get("gains", {})
    if "swing_kd" in gains and len(gains["swing_kd"]) != 3:
        raise ModelError(f"{where}, [gains]: swing_kd must have 3 entries (HAA, HFE, KFE), got {gains['swing_kd']!r}")
    sim = data.get("simulation", {})
    _check_table(f"{where}, [simulation]", sim, SIMULATION_KEYS)
    if isinstance(sim.get("armature"), list) and len(sim["armature"]) != n:
        raise ModelError(f"{where}, [simulation]: armature must be one number or {n} (one per joint), "
                         f"got {len(sim['armature'])}")
    for name, spec in data.get("gaits", {}).items():
        if not isinstance(spec, dict):
            raise ModelError(f"{where}: gaits.{name} must be a table, got {spec!r}")
        _check_table(f"{where}, [gaits.{name}]", spec, GAIT_KEYS)
