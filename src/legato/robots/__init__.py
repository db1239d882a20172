"""Robot profiles: a data file per robot (URDF source, feet, nominal posture, limits, gains).

Profiles live beside this file as TOML; :func:`load_profile` reads one by name or path and
:func:`load_robot` builds the :class:`legato.RobotModel` it describes. URDFs come from the
``example-robot-data`` wheel, never copied into Legato.
"""
from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np
import tomllib

from legato._core import RobotModel
from legato.errors import ModelError, UnknownNameError

_HERE = Path(__file__).parent

__all__ = ["RobotProfile", "available_robots", "load_profile", "load_robot", "robots_dir", "cmeel_prefix"]


def cmeel_prefix() -> Path:
    """site-packages/cmeel.prefix: where the PyPI wheels of Pinocchio, example-robot-data and
    the QP solvers keep their C++ side and data."""
    for entry in sys.path:
        candidate = Path(entry) / "cmeel.prefix"
        if (candidate / "share" / "example-robot-data").is_dir():
            return candidate
    raise ModelError(
        "example-robot-data's robots were not found on sys.path; install them with "
        "`pip install example-robot-data`"
    )


def robots_dir() -> Path:
    """Folder of example-robot-data's robots (inside site-packages/cmeel.prefix)."""
    return cmeel_prefix() / "share" / "example-robot-data" / "robots"


@dataclasses.dataclass(frozen=True)
class RobotProfile:
    name: str
    urdf: Path
    feet: list[str]
    joints: list[str]
    nominal_posture: np.ndarray  #: [rad], in the model's joint order
    base_height: float  #: [m]
    torque_limit: float  #: [N m]
    joint_acceleration_limit: float  #: [rad/s^2]
    friction: float
    gains: dict
    #: [locomotion] section: walking pattern generator and simulation settings (see hyq.toml)
    locomotion: dict = dataclasses.field(default_factory=dict)
    #: [gaits.NAME] sections: cycle_time, duty_factor and optionally liftoff_phase per gait
    gaits: dict = dataclasses.field(default_factory=dict)
    rest_posture: np.ndarray | None = None  #: [rad], model order; the stand-down posture


def available_robots() -> list[str]:
    return sorted(p.stem for p in _HERE.glob("*.toml"))


def load_profile(name_or_path: str | Path) -> RobotProfile:
    path = Path(name_or_path)
    if not path.suffix:
        path = _HERE / f"{name_or_path}.toml"
    if not path.is_file():
        raise UnknownNameError(
            f"unknown robot {str(name_or_path)!r}; known robots are {available_robots()} "
            "(or give the path of a profile file)"
        )
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ModelError(f"profile {path.name} is not valid TOML: {exc}") from None
    _check_profile(data, path)
    urdf = Path(data["urdf_path"])
    if "urdf_package" in data:
        urdf = robots_dir() / data["urdf_package"] / urdf
    elif not urdf.is_absolute():
        urdf = path.parent / urdf  # relative to the profile, not to the current directory
    posture = np.asarray(data["nominal_posture"], dtype=float)
    if posture.shape != (len(data["joints"]),):
        raise ModelError(
            f"profile {path.name}: nominal_posture must have {len(data['joints'])} entries, "
            f"got {posture.size}"
        )
    return RobotProfile(
        name=data["name"],
        urdf=urdf,
        feet=list(data["feet"]),
        joints=list(data["joints"]),
        nominal_posture=posture,
        base_height=float(data.get("base_height", 0.0)),
        torque_limit=float(data.get("torque_limit", 0.0)),
        joint_acceleration_limit=float(data["joint_acceleration_limit"]),
        friction=float(data["friction"]),
        gains=dict(data.get("gains", {})),
        locomotion=dict(data.get("locomotion", {})),
        gaits={k: dict(v) for k, v in data.get("gaits", {}).items()},
        rest_posture=_posture(data, "rest_posture", path) if "rest_posture" in data else None,
    )


#: A profile's keys: (type, required). [locomotion], [gains] and [gaits.NAME] are tables.
_PROFILE_KEYS = {
    "name": (str, True), "urdf_path": (str, True), "urdf_package": (str, False), "feet": (list, True),
    "joints": (list, True), "nominal_posture": (list, True), "rest_posture": (list, False),
    "joint_acceleration_limit": ((int, float), True), "friction": ((int, float), True),
    "base_height": ((int, float), False), "torque_limit": ((int, float), False),
    "locomotion": (dict, False), "gains": (dict, False), "gaits": (dict, False),
}


def _check_profile(data: dict, path: Path) -> None:
    unknown = set(data) - set(_PROFILE_KEYS)
    if unknown:
        raise UnknownNameError(f"profile {path.name}: unknown keys {sorted(unknown)}; known keys are "
                               f"{sorted(_PROFILE_KEYS)}")
    for key, (kind, required) in _PROFILE_KEYS.items():
        if key not in data:
            if required:
                raise ModelError(f"profile {path.name}: missing {key!r} (required keys: "
                                 f"{sorted(k for k, (_, r) in _PROFILE_KEYS.items() if r)})")
            continue
        v = data[key]
        if not isinstance(v, kind) or isinstance(v, bool):
            raise ModelError(f"profile {path.name}: {key} must be a "
                             f"{'number' if kind == (int, float) else kind.__name__}, got {v!r}")
    for key in ("feet", "joints"):
        if not all(isinstance(x, str) for x in data[key]) or not data[key]:
            raise ModelError(f"profile {path.name}: {key} must be a non-empty list of names, got {data[key]!r}")
        if len(set(data[key])) != len(data[key]):
            raise ModelError(f"profile {path.name}: {key} names a frame twice: {data[key]!r}")


def _posture(data: dict, key: str, path: Path) -> np.ndarray:
    posture = np.asarray(data[key], dtype=float)
    if posture.shape != (len(data["joints"]),):
        raise ModelError(f"profile {path.name}: {key} must have {len(data['joints'])} entries, got {posture.size}")
    return posture


def load_robot(name_or_profile: str | RobotProfile) -> tuple[RobotModel, RobotProfile]:
    """The model and profile of a robot; the posture is reordered to the model's joint order."""
    profile = (
        name_or_profile if isinstance(name_or_profile, RobotProfile) else load_profile(name_or_profile)
    )
    model = RobotModel.from_urdf_file(str(profile.urdf), profile.feet)
    index = {name: i for i, name in enumerate(profile.joints)}
    missing = [j for j in model.joint_names if j not in index]
    if missing:
        raise UnknownNameError(f"profile {profile.name}: joints {missing} of the URDF are not listed")
    if list(profile.joints) == list(model.joint_names):
        return model, profile  # already in the model's order
    posture = np.array([profile.nominal_posture[index[j]] for j in model.joint_names])
    rest = None
    if profile.rest_posture is not None:
        rest = np.array([profile.rest_posture[index[j]] for j in model.joint_names])
    return model, dataclasses.replace(profile, nominal_posture=posture, rest_posture=rest,
                                      joints=list(model.joint_names))
