"""The locomotion controller of Fig. 3 for a robot profile: estimators, walking pattern
generator and whole-body controller, one C++ call per tick.

    >>> import legato
    >>> loco = legato.make_locomotion("hyq", stack="S1")
    >>> loco.stand_up(); loco.start_walking()
    >>> tau = loco.update(quat_xyzw, gyro, q, dq, tau_measured)   # every 1 ms
"""

from __future__ import annotations

import dataclasses

import numpy as np

from legato._checks import check_number
from legato._core import (
    Gait,
    HqpSettings,
    LocomotionCommand,
    LocomotionController,
    LocomotionParameters,
    S1Weights,
    parse_stack_kind,
    with_changes,
)
from legato.errors import InvalidParameterError, UnknownNameError
from legato.robots import RobotProfile, load_robot

__all__ = ["make_locomotion", "profile_gaits", "locomotion_parameters", "command", "envelope"]

_GAIT_FACTORIES = {"trot": Gait.trot, "crawl": Gait.crawl}
#: [gaits.NAME] keys of a profile.
GAIT_KEYS = ("cycle_time", "duty_factor", "liftoff_phase", "max_speed", "fast_speed", "fast_from_speed",
             "fast_cycle_time", "fast_duty_factor")
#: The [gaits.NAME] numbers set on a Gait field of the same name after it is made.
_GAIT_FIELD_KEYS = GAIT_KEYS[3:]
#: [gains] keys of a profile (Sec. 5): LocomotionParameters fields.
GAIN_KEYS = ("stance_kp", "stance_kd", "swing_kp", "swing_kd", "orientation_kp", "orientation_kd")


def profile_gaits(profile: RobotProfile) -> list[Gait]:
    """The gaits of a profile's [gaits.NAME] sections (trot and crawl by default), trot first."""
    specs = dict(profile.gaits) or {"trot": {}, "crawl": {}}
    gaits = []
    for name, spec in specs.items():
        unknown = [k for k in spec if k not in GAIT_KEYS]
        if unknown:
            raise UnknownNameError(f"profile {profile.name}, [gaits.{name}]: unknown keys {unknown}; "
                                   f"known keys are {list(GAIT_KEYS)}")
        if "liftoff_phase" in spec:
            g = Gait(name, float(spec.get("cycle_time", 1.0)), float(spec.get("duty_factor", 0.6)),
                     [float(p) for p in spec["liftoff_phase"]])
        elif name in _GAIT_FACTORIES:
            g = _GAIT_FACTORIES[name]()
            if "cycle_time" in spec:
                g.cycle_time = float(spec["cycle_time"])
            if "duty_factor" in spec:
                g.duty_factor = float(spec["duty_factor"])
        else:
            raise InvalidParameterError(
                f"profile {profile.name}: gait {name!r} needs a liftoff_phase list (one phase in "
                f"[0, 1) per foot, in the order {profile.feet})"
            )
        for key in _GAIT_FIELD_KEYS:
            if key in spec:
                setattr(g, key, float(spec[key]))
        g.validate(len(profile.feet))
        gaits.append(g)
    gaits.sort(key=lambda g: g.name != "trot")
    return gaits


def locomotion_parameters(profile: RobotProfile, **overrides) -> LocomotionParameters:
    """LocomotionParameters from a profile's [locomotion] section (any LocomotionParameters field,
    the supervisor's thresholds among them) and [gains] section, then `overrides`. A key that is
    no field is an error that names it."""
    loco = dict(profile.locomotion)
    unknown = [k for k in profile.gains if k not in GAIN_KEYS]
    if unknown:
        raise UnknownNameError(f"profile {profile.name}: unknown [gains] keys {unknown}; known keys are {list(GAIN_KEYS)}")
    try:
        p = with_changes(LocomotionParameters(), **loco, **profile.gains)
    except UnknownNameError as exc:
        raise UnknownNameError(f"profile {profile.name}, [locomotion]: {exc}") from None
    if "reach_depth" not in loco:
        p.reach_depth = p.step_height
    p.joint_acceleration_limit = profile.joint_acceleration_limit
    p.nominal_posture = np.asarray(profile.nominal_posture, dtype=float)
    if profile.rest_posture is not None:
        p.rest_posture = np.asarray(profile.rest_posture, dtype=float)
    return with_changes(p, **overrides) if overrides else p


def make_locomotion(robot: str | RobotProfile = "hyq", stack: str = "S1", backend: str = "activeset",
                    s1_weights=(1e6, 1e3), friction: float | None = None, **overrides) -> LocomotionController:
    """A LocomotionController for a robot profile (a shipped robot: legato.available_robots(), or a profile path).
    `friction`: the friction coefficient of the cones (Eq. 10; default the profile's, 0.8): set
    it to the floor's, or lower, on a slippery floor."""
    kind = parse_stack_kind(str(stack))
    model, profile = load_robot(robot)
    if friction is not None:
        check_number(friction, "friction", 0.0, strict=True)
        profile = dataclasses.replace(profile, friction=float(friction))
    settings = HqpSettings()
    settings.backend = backend
    weights = s1_weights if isinstance(s1_weights, S1Weights) else S1Weights(*[float(w) for w in s1_weights])
    ctrl = LocomotionController(model, locomotion_parameters(profile, **overrides), profile_gaits(profile),
                                kind.name, settings, profile.friction, weights)
    ctrl.profile = profile  # type: ignore[attr-defined]
    return ctrl


def command(vx=0.0, vy=0.0, yaw_rate=0.0, roll=0.0, pitch=0.0, yaw=0.0, height=-1.0,
            step_height=-1.0) -> LocomotionCommand:
    """A LocomotionCommand from keywords (m/s, rad/s, rad, m; height <= 0: nominal)."""
    c = LocomotionCommand()
    c.twist = np.array([vx, vy, yaw_rate], dtype=float)
    c.rpy = np.array([roll, pitch, yaw], dtype=float)
    c.height = float(height)
    c.step_height = float(step_height)
    return c


def envelope(robot: str | RobotProfile = "hyq") -> dict:
    """The command envelope a profile's parameters give (what the command shaping lets through;
    a command outside is clamped and flagged in the log's command_clamped column, or, for roll,
    pitch beyond max_command_tilt and step height, refused with an error): per gait the largest
    |v| + |yaw rate| r_hip [m/s] (max_stride over the stance time, and the gait's max_speed),
    the largest speed and yaw rate alone (also within max_command_speed and max_command_yaw_rate);
    the roll and pitch offsets [rad] (tilt_envelope); the height range [m]; the step height [m]."""
    import warnings

    from legato.robots.checks import ProfileWarning

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ProfileWarning)
        model, profile = load_robot(robot)
    p = locomotion_parameters(profile)
    r_hip = max(float(np.linalg.norm(np.asarray(model.hip_position_base(i))[:2])) for i in range(model.n_feet))
    gaits = {}
    for g in profile_gaits(profile):
        reach = g.reach_speed(p.max_stride)  # |v| + |yaw rate| r_hip, within max_speed, at the timing of that speed
        gaits[g.name] = {"reach": reach, "speed": min(reach, p.max_command_speed),
                         "lateral_speed": min(reach, p.max_command_speed, p.max_command_lateral_speed),
                         "yaw_rate": min(reach / r_hip, p.max_command_yaw_rate),
                         "cycle_time": g.cycle_time, "duty_factor": g.duty_factor}
        if g.speed_adapted:
            gaits[g.name]["fast"] = {"speed": g.fast_speed, "from_speed": g.fast_from_speed,
                                     "cycle_time": g.fast_cycle_time, "duty_factor": g.fast_duty_factor}
    return {"robot": profile.name, "hip_radius": r_hip, "gaits": gaits, "tilt": p.tilt_envelope,
            "height": (p.min_height_fraction * p.nominal_height, p.max_height_fraction * p.nominal_height),
            "nominal_height": p.nominal_height, "step_height": (p.step_height, p.max_step_height)}
