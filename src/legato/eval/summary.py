"""The run's summary: motion against command over the walking phase, from ground truth, and
the controller's own counters. What `legato run` prints and summary.json holds."""

from __future__ import annotations

import numpy as np

from legato._core import LocomotionMode, SafetyReason, TickStatus
from legato.eval.metrics import base_velocity_horizontal, quat_wxyz_to_rpy, support_height

__all__ = ["summarize", "joint_ranges", "FALL_TILT_RAD", "END_STOP_RAD"]

#: A fall: roll or pitch beyond this [rad], or the trunk touching the ground (issue 4's definition).
FALL_TILT_RAD = 1.0


#: A joint "on its end stop": within this of a position limit of the simulated robot [rad].
END_STOP_RAD = 0.01


def run_failed(summary: dict) -> bool:
    """The run fell (MuJoCo's ground truth), failed (MuJoCo), or the supervisor sent the controller
    to a safe mode: a trip lowers the robot in Damping, whose trunk may touch the ground many
    seconds later or, in a short run, never (`legato run`'s exit status, the battery's failures)."""
    return bool(summary["fell"] or summary.get("failed") or summary.get("safe_mode"))


def joint_ranges(model, names) -> np.ndarray:
    """(n, 2) [lower, upper] of a MuJoCo model's joints by name (+-inf where a joint has no
    limit), in the order given."""
    import mujoco

    rows = []
    for name in names:
        j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if j < 0:
            raise KeyError(f"no joint named {name!r} in the MuJoCo model")
        rows.append(model.jnt_range[j] if model.jnt_limited[j] else (-np.inf, np.inf))
    return np.array(rows, dtype=float).reshape(-1, 2)


def _end_stops(qpos, walk, joint_range, names) -> dict:
    """Walking ticks with a joint within END_STOP_RAD of its limit (the mechanical stop the
    controller does not know of), in all and per joint (by name; those with any)."""
    if joint_range is None or len(joint_range) == 0:
        return {"ticks": 0, "fraction": 0.0, "by_joint": {}}
    q = qpos[walk, 7:7 + len(joint_range)]
    at = (q < joint_range[:, 0] + END_STOP_RAD) | (q > joint_range[:, 1] - END_STOP_RAD)
    any_ = at.any(axis=1)
    per = at.sum(axis=0)
    return {"ticks": int(any_.sum()), "fraction": float(any_.mean()),
            "by_joint": {names[j]: int(per[j]) for j in np.flatnonzero(per)}}


def _stats(x) -> dict:
    return {"mean": float(np.mean(x)), "mean_abs": float(np.mean(np.abs(x))), "max_abs": float(np.max(np.abs(x)))}


#: Stood up: the true base height, over the half second from the walk start, reached this
#: fraction of the height reference (a robot that never rose reports it was standing otherwise).
STOOD_HEIGHT_FRACTION = 0.8


def _reached_height(t, height, reference, walk_start) -> bool:
    window = (t >= walk_start) & (t < walk_start + 0.5)
    if not window.any():
        return False
    h = np.where(np.isfinite(height[window]), height[window], 0.0)
    return bool(np.median(h) >= STOOD_HEIGHT_FRACTION * np.median(reference[window]))


def _clamped(c, col, walk) -> dict:
    """Walking ticks on which the command was outside the envelope and clamped, by kind (the
    CommandClamp bits of the log's command_clamped column)."""
    bits = c[walk, col("command_clamped")].astype(int)
    return {"twist": int(((bits & 1) > 0).sum()), "height": int(((bits & 2) > 0).sum()),
            "tilt": int(((bits & 4) > 0).sum())}


def summarize(t, arrays, columns, walk_start, dt, ctrl_times, wall, stats) -> dict:
    """The summary of a logged run. `stats` holds the controller's counters (touchdowns,
    late_touchdowns, saturated_ticks) at the end of the run."""
    qpos, qvel, cmd = arrays["qpos"], arrays["qvel"], arrays["command"]
    c = arrays["controller"]
    col = columns["controller"].index
    mode, status = c[:, col("mode")], c[:, col("wbc_status")]
    rpy = quat_wxyz_to_rpy(qpos[:, 3:7])
    walk = t >= walk_start
    if not walk.any():  # the run ended (a MuJoCo failure) before the walk start
        walk = np.ones_like(walk)
    # Skip the first second of walking: the command ramps in and the first steps start.
    steady = t >= walk_start + min(1.0, 0.25 * (t[-1] - walk_start))
    if not steady.any():
        steady = walk
    vx_h, vy_h, wz = base_velocity_horizontal(qpos, qvel)
    i0 = np.argmax(walk)
    disp = qpos[-1, :2] - qpos[i0, :2]
    ref_r, ref_p = c[:, col("roll_reference")], c[:, col("pitch_reference")]
    non_foot, trunk = arrays["non_foot_contacts"][:, 0], arrays["non_foot_contacts"][:, 1]
    tipped = (np.abs(rpy[:, 0]) > FALL_TILT_RAD) | (np.abs(rpy[:, 1]) > FALL_TILT_RAD)
    fall_ticks = np.nonzero((tipped | (trunk > 0)) & walk)[0]
    falls = fall_ticks.size > 0
    stood = np.isin(mode, [LocomotionMode.STANDING.value, LocomotionMode.WALKING.value])
    active = mode != LocomotionMode.IDLE.value
    true_height = support_height(arrays)
    height_err = true_height - c[:, col("height_reference")]
    height_err = np.where(np.isfinite(height_err), height_err, 0.0)
    mean_cmd = cmd[steady].mean(axis=0)
    # The first safe mode the controller entered, why, and when (s after the walk start).
    safe = np.nonzero(np.isin(mode, [LocomotionMode.DAMPING.value, LocomotionMode.PASSIVE.value]))[0]
    safe_mode = safe_reason = safe_time = None
    if safe.size:
        i = safe[0]
        safe_mode = LocomotionMode(int(mode[i])).name.lower()
        safe_reason = SafetyReason(int(c[i, col("safety_reason")])).name.lower()
        safe_time = float(t[i] - walk_start)
    return {
        "duration_walking_s": float(t[-1] - walk_start + dt),
        "distance_m": float(np.linalg.norm(disp)),
        "displacement_xy_m": [float(disp[0]), float(disp[1])],
        "mean_velocity": {"vx": float(vx_h[steady].mean()), "vy": float(vy_h[steady].mean()),
                          "yaw_rate": float(wz[steady].mean())},
        "mean_command": {"vx": float(mean_cmd[0]), "vy": float(mean_cmd[1]), "yaw_rate": float(mean_cmd[2])},
        "roll_error_rad": _stats(rpy[steady, 0] - ref_r[steady]),
        "pitch_error_rad": _stats(rpy[steady, 1] - ref_p[steady]),
        "max_abs_roll_rad": float(np.abs(rpy[walk, 0]).max()),
        "max_abs_pitch_rad": float(np.abs(rpy[walk, 1]).max()),
        "height_error_m": _stats(height_err[steady]),
        "fell": bool(falls),
        "fall_time_s": float(t[fall_ticks[0]] - walk_start) if falls else None,
        "safe_mode": safe_mode,
        "safe_mode_reason": safe_reason,
        "safe_mode_time_s": safe_time,
        "sensor_readings_replaced": int(c[:, col("sensors_replaced")].sum()),
        "non_foot_contact_ticks": int((non_foot[walk] > 0).sum()),
        "trunk_contact_ticks": int((trunk[walk] > 0).sum()),
        "command_clamped_ticks": _clamped(c, col, walk),
        "stood_up": bool(stood[walk].all()) and _reached_height(t, true_height, c[:, col("height_reference")], walk_start),
        "late_touchdowns": int(stats["late_touchdowns"]),
        "touchdowns": int(stats["touchdowns"]),
        "step_reflexes": int(stats["step_reflexes"]),
        "saturated_ticks": int(stats["saturated_ticks"]),
        "end_stop_ticks": _end_stops(qpos, walk, stats.get("joint_range"),
                                     [n[2:] for n in columns["qpos"][7:]]),
        "torque_limits_engaged_ticks": int(c[walk, col("torque_limits_engaged")].sum()),
        "wbc_failed_ticks": int(((status == TickStatus.FAILED.value) & active).sum()),
        "wbc_degraded_ticks": int(((status == TickStatus.DEGRADED.value) & active).sum()),
        "controller_us": {"median": float(np.median(ctrl_times[walk])), "p99": float(np.percentile(ctrl_times[walk], 99)),
                          "max": float(ctrl_times[walk].max())},
        "wall_s": float(wall),
        "real_time_factor": float((t[-1] + dt) / wall),
    }
