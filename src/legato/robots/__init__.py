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
from legato.robots import schema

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
    """A parsed, validated profile (docs/profiles.md documents every key)."""

    name: str
    urdf: Path
    feet: list[str]
    joints: list[str]
    nominal_posture: np.ndarray  #: [rad], in `joints` order
    joint_acceleration_limit: float  #: [rad/s^2]
    friction: float  #: the controller's cones
    gains: dict
    #: [locomotion] section: LocomotionParameters fields
    locomotion: dict = dataclasses.field(default_factory=dict)
    #: [gaits.NAME] sections: cycle_time, duty_factor and optionally liftoff_phase per gait
    gaits: dict = dataclasses.field(default_factory=dict)
    rest_posture: np.ndarray | None = None  #: [rad], `joints` order; the stand-down posture
    #: [simulation] section: armature, friction (the floor's), foot_radius, limb_radius
    simulation: dict = dataclasses.field(default_factory=dict)
    torque_limit: np.ndarray | None = None  #: [N m], `joints` order; None: the URDF's
    path: Path | None = None  #: the profile file

    def armature(self) -> np.ndarray:
        """[kg m^2] per joint, `joints` order."""
        a = self.simulation.get("armature", 0.0)
        return np.broadcast_to(np.asarray(a, dtype=float), (len(self.joints),)).copy()


def available_robots() -> list[str]:
    return sorted(p.stem for p in _HERE.glob("*.toml"))


def load_profile(name_or_path: str | Path) -> RobotProfile:
    """A profile by name (a shipped robot) or path, checked against the schema (unknown keys
    and wrong types are errors). The physical checks run in :func:`load_robot`."""
    path = Path(name_or_path)
    if not path.suffix:
        path = _HERE / f"{name_or_path}.toml"
    if not path.is_file():
        raise UnknownNameError(
            f"unknown robot {str(name_or_path)!r}{schema.closest(str(name_or_path), available_robots())}; "
            f"known robots are {available_robots()} (or give the path of a profile file)"
        )
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ModelError(f"profile {path.name} is not valid TOML: {exc}") from None
    schema.validate(data, f"profile {path.name}")
    urdf = Path(data["urdf_path"])
    if "urdf_package" in data:
        urdf = robots_dir() / data["urdf_package"] / urdf
    elif not urdf.is_absolute():
        urdf = path.parent / urdf  # relative to the profile, not to the current directory
    if not urdf.is_file():
        raise ModelError(f"profile {path.name}: no URDF at {urdf}")
    n = len(data["joints"])
    torque = data.get("torque_limit")
    return RobotProfile(
        name=data["name"],
        urdf=urdf,
        feet=list(data["feet"]),
        joints=list(data["joints"]),
        nominal_posture=np.asarray(data["nominal_posture"], dtype=float),
        joint_acceleration_limit=float(data.get("joint_acceleration_limit", 500.0)),
        friction=float(data.get("friction", 0.8)),
        gains=dict(data.get("gains", {})),
        locomotion=dict(data.get("locomotion", {})),
        gaits={k: dict(v) for k, v in data.get("gaits", {}).items()},
        rest_posture=np.asarray(data["rest_posture"], dtype=float) if "rest_posture" in data else None,
        simulation=dict(data.get("simulation", {})),
        torque_limit=None if torque is None else np.broadcast_to(np.asarray(torque, dtype=float), (n,)).copy(),
        path=path,
    )


def load_robot(name_or_profile: str | RobotProfile, check: bool = True) -> tuple[RobotModel, RobotProfile]:
    """The model and profile of a robot; the postures and per-joint values are reordered to the
    model's joint order, the profile's armature and torque limits are set on the model, and the
    profile's physical checks run (legato.robots.checks): an error raises ModelError naming
    every problem found, a warning is a ProfileWarning."""
    profile = (
        name_or_profile if isinstance(name_or_profile, RobotProfile) else load_profile(name_or_profile)
    )
    model = RobotModel.from_urdf_file(str(profile.urdf), profile.feet)
    index = {name: i for i, name in enumerate(profile.joints)}
    missing = [j for j in model.joint_names if j not in index]
    extra = [j for j in profile.joints if j not in model.joint_names]
    if missing or extra:
        raise UnknownNameError(f"profile {profile.name}: joints {missing} of the URDF are not listed"
                               if missing else f"profile {profile.name}: joints {extra} are not in the URDF "
                               f"(its joints: {list(model.joint_names)})")
    if list(profile.joints) != list(model.joint_names):
        order = [index[j] for j in model.joint_names]

        def reorder(v):
            return None if v is None else np.asarray(v)[order]
        sim = dict(profile.simulation)
        if isinstance(sim.get("armature"), list):
            sim["armature"] = [float(x) for x in reorder(sim["armature"])]
        profile = dataclasses.replace(profile, nominal_posture=reorder(profile.nominal_posture),
                                      rest_posture=reorder(profile.rest_posture),
                                      torque_limit=reorder(profile.torque_limit), simulation=sim,
                                      joints=list(model.joint_names))
    model.armature = profile.armature()
    if profile.torque_limit is not None:
        model.set_joint_torque_limit(profile.torque_limit)
    if check:
        from legato.robots.checks import raise_on_errors
        raise_on_errors(model, profile)
    return model, profile
