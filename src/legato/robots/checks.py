"""The physical checks of a robot profile, run whenever one is loaded and by ``legato robot check``.

Errors (the robot cannot walk as described): feet not in the order LF, RF, LH, RH; postures
outside the joint limits; the centre of mass far from the feet's centroid in the nominal posture;
a nominal height the nominal posture does not stand at; a leg stretched straight; a minimum
normal force the weight cannot supply on every foot; a contact threshold a diagonal pair cannot
reach; standing torques beyond the limits. Warnings: what is suspicious but may be meant (limits
that look like placeholders, a centre of mass off the centroid by more than usual).
"""
from __future__ import annotations

import dataclasses
import warnings

import numpy as np

from legato.errors import ModelError
from legato.robots.geometry import FOOT_ORDER, Quadruped

__all__ = ["Finding", "ProfileWarning", "check_robot", "raise_on_errors"]

#: CoM to feet centroid offset, as a fraction of the feet's half extent (x, y): warning, error.
COM_WARNING, COM_ERROR = 0.12, 0.25


class ProfileWarning(UserWarning):
    """A profile value that is suspicious but may be meant."""


@dataclasses.dataclass(frozen=True)
class Finding:
    level: str  #: "error" or "warning"
    check: str
    message: str

    def __str__(self) -> str:
        return f"{self.level}: {self.check}: {self.message}"


def _defaults():
    from legato.robots.schema import locomotion_fields
    return locomotion_fields()


def check_robot(model, profile) -> list[Finding]:
    """Every finding for a profile and its model (the model's joint order)."""
    out: list[Finding] = []

    def add(level, check, message):
        out.append(Finding(level, check, message))

    d = _defaults()
    loco = {**{k: d[k] for k in ("nominal_height", "contact_threshold", "min_normal_force", "step_height")},
            **profile.locomotion}
    nf = len(profile.feet)
    # Foot order, from the hips.
    if nf == 4:
        hips = np.array([model.hip_position_base(i)[:2] for i in range(nf)])
        rel = hips - hips.mean(axis=0)
        slot = [("L" if y > 0 else "R") + ("F" if x > 0 else "H") for x, y in rel]
        if slot != list(FOOT_ORDER):
            by_slot = dict(zip(slot, profile.feet, strict=True))
            hint = ""
            if sorted(slot) == sorted(FOOT_ORDER):
                hint = f"; in that order they are {[by_slot[o] for o in FOOT_ORDER]}"
            add("error", "foot order", f"feet must be LF, RF, LH, RH; the hips of {profile.feet} are at "
                f"{slot}{hint}")
    lo, hi = np.asarray(model.joint_position_lower), np.asarray(model.joint_position_upper)
    for key in ("nominal_posture", "rest_posture"):
        q = getattr(profile, key)
        if q is None:
            continue
        bad = [(model.joint_names[j], float(q[j])) for j in range(len(q)) if not lo[j] - 1e-3 <= q[j] <= hi[j] + 1e-3]
        if bad:
            add("error", "joint limits", f"{key} outside the URDF's limits: "
                + ", ".join(f"{n} = {v:.3f} not in [{lo[model.joint_names.index(n)]:.3f}, "
                            f"{hi[model.joint_names.index(n)]:.3f}]" for n, v in bad))
    weight = model.total_mass * model.gravity
    if loco["min_normal_force"] * nf >= weight:
        add("error", "normal force", f"min_normal_force {loco['min_normal_force']:g} N x {nf} feet is not below "
            f"the weight ({weight:.1f} N): the QP would push the robot up")
    if loco["contact_threshold"] >= 0.5 * weight:
        add("error", "contact threshold", f"contact_threshold {loco['contact_threshold']:g} N: a diagonal pair "
            f"carries half the weight ({0.5 * weight:.1f} N), so a foot may never read its touch-down")
    if nf != 4:
        return out
    try:
        robot = Quadruped(profile.urdf, profile.feet)
    except ModelError as exc:
        add("error", "legs", str(exc))
        return out
    order = [robot.joint_names.index(n) for n in model.joint_names]
    q = np.zeros(robot.n)
    q[order] = profile.nominal_posture
    feet = robot.feet_base(q)
    com = robot.com_base(q)
    half = 0.5 * (feet[:, :2].max(axis=0) - feet[:, :2].min(axis=0))
    off = com[:2] - feet[:, :2].mean(axis=0)
    frac = np.abs(off) / np.maximum(half, 1e-6)
    msg = (f"in the nominal posture the CoM is ({off[0]:+.3f}, {off[1]:+.3f}) m from the feet's centroid, "
           f"{frac.max():.0%} of the feet's half extent ({half[0]:.3f}, {half[1]:.3f}) m")
    if frac.max() > COM_ERROR:
        add("error", "CoM over support", msg + f" (limit {COM_ERROR:.0%}): move the feet under the CoM")
    elif frac.max() > COM_WARNING:
        add("warning", "CoM over support", msg)
    stand = -float(feet[:, 2].mean())
    h = float(loco["nominal_height"])
    if not 0.75 * stand <= h <= 1.05 * stand:
        add("error", "nominal height", f"nominal_height {h:g} m, but the nominal posture stands at {stand:.3f} m "
            f"(expected 0.75 to 1.05 of it)")
    for i, leg in enumerate(robot.legs):
        flex = robot.joint_positions(q, i)[1]
        reach = float(np.linalg.norm(feet[i] - flex))
        if reach > 0.97 * leg.length:
            add("error", "reach", f"{leg.foot}: the nominal posture stretches the leg to {reach:.3f} m of its "
                f"{leg.length:.3f} m (a straight leg is singular; bend the knee)")
    if loco["step_height"] > 0.5 * robot.leg_length:
        add("warning", "step height", f"step_height {loco['step_height']:g} m is more than half the leg "
            f"length ({robot.leg_length:.3f} m)")
    tau = np.abs(robot.stance_torques(q))[order]
    limit = np.asarray(model.joint_torque_limit)
    over = [(model.joint_names[j], tau[j], limit[j]) for j in range(len(tau)) if limit[j] > 0 and tau[j] > limit[j]]
    if over:
        add("error", "torque limits", "standing in the nominal posture needs more than the limits: "
            + ", ".join(f"{n} {t:.1f} > {lim:.1f} N m" for n, t, lim in over))
    if (limit <= 0).any():
        add("warning", "torque limits", f"no effort limit for {[model.joint_names[j] for j in np.nonzero(limit <= 0)[0]]}: "
            "torques are not clipped")
    elif limit.max() > 50.0 * weight * robot.leg_length:
        add("warning", "torque limits", f"effort limits up to {limit.max():g} N m (> 50 x weight x leg length) look "
            "like placeholders: set torque_limit to the actuators' own")
    vel = np.asarray(model.joint_velocity_limit)
    if (vel <= 0).any():
        add("warning", "velocity limits", "some joints have no velocity limit: the supervisor's speed check is off for them")
    return out


def raise_on_errors(model, profile) -> list[Finding]:
    """Runs the checks: errors raise one ModelError naming them all, warnings are ProfileWarnings."""
    findings = check_robot(model, profile)
    errors = [f for f in findings if f.level == "error"]
    if errors:
        raise ModelError(f"profile {profile.name}: " + "; ".join(f"{f.check}: {f.message}" for f in errors))
    for f in findings:
        warnings.warn(f"profile {profile.name}: {f.check}: {f.message}", ProfileWarning, stacklevel=3)
    return findings
