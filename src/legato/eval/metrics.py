"""Evaluation metrics of a run (issue 4). Every definition is here and in the README.

Signals are ground truth from the simulator against the controller's references:

* **roll, pitch, yaw** [rad]: the base orientation (MuJoCo, ZYX angles) minus the orientation
  task's reference (commanded offsets, the integrated yaw, the terrain estimate if on); the yaw
  error is wrapped to (-pi, pi].
* **height** [m]: the base height above the feet in contact (MuJoCo's base position minus the
  mean height of the feet whose contact force exceeds 1 N, the ground truth of Eq. 17) minus
  the height reference.
* **foot X, Y, Z** [m] (LF and RH, as Table 3): the foot's position relative to the base, in the
  world's orientation (MuJoCo), minus the walking pattern generator's reference for that foot in
  the same frame (swing: Eq. 27; stance: the CLIK-integrated posture's foot).
* For each: **mean** = mean of |e|, **std** = standard deviation of e, over the evaluation window
  (from one second after the walk start to the end, or to the first fall).
* **velocity error** [m/s, rad/s]: mean |v - v_cmd| of the base's forward and lateral velocity in
  the horizontal frame and of the yaw rate, against the command in force, same window.
* **distance** [m]: the length of the base's path in the ground plane (sampled at 10 Hz), and the
  straight-line displacement, from the walk start.
* **fall**: roll or pitch beyond 1 rad, or the trunk touching the ground; its time after the walk
  start. Falls = 0 or 1 per run.
* **controller time** [us]: the C++ tick (estimators, WPG, WBC), median and 99th percentile while
  walking. **real-time factor**: simulated time / wall time of the whole loop.
"""
from __future__ import annotations

import numpy as np

__all__ = ["PAPER_TABLE3", "tracking_stats", "wrap", "path_length", "quat_wxyz_to_rpy", "support_height",
           "base_velocity_horizontal", "compute_metrics", "table3_markdown"]

#: Raiola et al. 2020, Table 3 (HyQ, flat terrain, crawl then trot, orientation and height
#: references): mean and standard deviation of the errors.
PAPER_TABLE3 = {
    "roll": (0.0050, 0.0145), "pitch": (0.0072, 0.0187), "yaw": (0.0017, 0.0043),
    "height": (0.0071, 0.0145),
    "RH-X": (0.0303, 0.0186), "RH-Y": (0.0203, 0.0128), "RH-Z": (0.0016, 0.0027),
    "LF-X": (0.0235, 0.0152), "LF-Y": (0.0202, 0.0201), "LF-Z": (0.0006, 0.0022),
}
_UNITS = {"roll": "rad", "pitch": "rad", "yaw": "rad", "height": "m"}


def wrap(a: np.ndarray) -> np.ndarray:
    """Angles wrapped to (-pi, pi]."""
    return np.arctan2(np.sin(a), np.cos(a))


def tracking_stats(measured: np.ndarray, reference: np.ndarray, angle: bool = False) -> dict:
    """mean |e| and std e of e = measured - reference (angles wrapped)."""
    e = np.asarray(measured, dtype=float) - np.asarray(reference, dtype=float)
    if angle:
        e = wrap(e)
    e = e[np.isfinite(e)]
    if e.size == 0:
        return {"mean": float("nan"), "std": float("nan")}
    return {"mean": float(np.mean(np.abs(e))), "std": float(np.std(e))}


def path_length(xy: np.ndarray, stride: int = 100) -> float:
    """Length of a planar path sampled every `stride` rows (10 Hz at 1 kHz)."""
    p = np.asarray(xy)[::stride]
    if len(p) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


# ---------------------------------------------------------------- ground-truth signals of a log
def quat_wxyz_to_rpy(q: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw (ZYX) of quaternions (..., 4) in (w, x, y, z)."""
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
                     np.arcsin(np.clip(2 * (w * y - z * x), -1, 1)),
                     np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))], axis=-1)


def support_height(arrays: dict) -> np.ndarray:
    """Ground truth of Eq. 17's quantity: the base height above the mean height of the feet in
    contact (contact force above 1 N); NaN where no foot is in contact."""
    n = len(arrays["qpos"])
    feet_z = arrays["feet"].reshape(n, -1, 3)[:, :, 2]
    contact = arrays["contact_forces"].reshape(n, -1, 3)[:, :, 2] > 1.0
    with np.errstate(invalid="ignore", divide="ignore"):
        support = np.where(contact, feet_z, 0.0).sum(axis=1) / contact.sum(axis=1)
    return arrays["qpos"][:, 2] - support


def base_velocity_horizontal(qpos: np.ndarray, qvel: np.ndarray) -> tuple:
    """Forward and lateral base velocity in H, and the yaw rate in W, from MuJoCo's state."""
    yaw = quat_wxyz_to_rpy(qpos[:, 3:7])[:, 2]
    vx = np.cos(yaw) * qvel[:, 0] + np.sin(yaw) * qvel[:, 1]
    vy = -np.sin(yaw) * qvel[:, 0] + np.cos(yaw) * qvel[:, 1]
    w, x, y, z = (qpos[:, 3 + i] for i in range(4))
    # Third row of the rotation matrix times the angular velocity in the base frame.
    wz = (2 * (x * z - w * y)) * qvel[:, 3] + (2 * (y * z + w * x)) * qvel[:, 4] + (1 - 2 * (x * x + y * y)) * qvel[:, 5]
    return vx, vy, wz


def compute_metrics(log, feet=None, labels=("LF", "RH")) -> dict:
    """The metrics above for a RunLog; `feet` default to the profile's LF and RH (first, last)."""
    if feet is None:
        feet = (log.meta["feet"][0], log.meta["feet"][-1])
    t, dt = log.t, log.dt
    a, cols = log.arrays, log.columns
    c = a["controller"]
    col = cols["controller"].index
    qpos, qvel = a["qpos"], a["qvel"]
    rpy = quat_wxyz_to_rpy(qpos[:, 3:7])
    s = log.summary
    start = log.walk_start + 1.0
    end = log.walk_start + s["fall_time_s"] if s.get("fell") and s.get("fall_time_s") is not None else t[-1] + dt
    win = (t >= start) & (t < end)
    if win.sum() < 10:
        win = t >= log.walk_start
    m = {}
    m["roll"] = tracking_stats(rpy[win, 0], c[win, col("roll_reference")], angle=True)
    m["pitch"] = tracking_stats(rpy[win, 1], c[win, col("pitch_reference")], angle=True)
    m["yaw"] = tracking_stats(rpy[win, 2], c[win, col("yaw_reference")], angle=True)
    nf = len(log.meta["feet"])
    feet_w = a["feet"].reshape(len(t), nf, 3)
    m["height"] = tracking_stats(support_height(a)[win], c[win, col("height_reference")])
    names = log.meta["feet"]
    for foot, label in zip(feet, labels, strict=True):
        i = names.index(foot)
        rel = feet_w[:, i, :] - qpos[:, :3]
        for k, axis in enumerate("XYZ"):
            ref = c[:, col(f"foot_reference_{i}_{'xyz'[k]}")]
            m[f"{label}-{axis}"] = tracking_stats(rel[win, k], ref[win])
    vx, vy, wz = base_velocity_horizontal(qpos, qvel)
    cmd = a["command"]
    m["velocity_error"] = {
        "vx": float(np.mean(np.abs(vx[win] - cmd[win, 0]))),
        "vy": float(np.mean(np.abs(vy[win] - cmd[win, 1]))),
        "yaw_rate": float(np.mean(np.abs(wz[win] - cmd[win, 2]))),
    }
    walk = t >= log.walk_start
    i0 = int(np.argmax(walk))
    m["distance_m"] = path_length(qpos[walk, :2])
    m["displacement_m"] = float(np.linalg.norm(qpos[-1, :2] - qpos[i0, :2]))
    m["progress_x_m"] = float(qpos[-1, 0] - qpos[i0, 0])
    m["falls"] = int(bool(s.get("fell")))
    m["failed"] = bool(s.get("failed"))
    m["failure"] = s.get("failure")
    m["safe_mode"] = s.get("safe_mode")
    m["safe_mode_reason"] = s.get("safe_mode_reason")
    m["safe_mode_time_s"] = s.get("safe_mode_time_s")
    m["fall_time_s"] = s.get("fall_time_s")
    m["end_stop_fraction"] = float(s.get("end_stop_ticks", {}).get("fraction", 0.0))
    m["controller_us"] = dict(s["controller_us"])
    m["real_time_factor"] = s["real_time_factor"]
    m["window_s"] = [float(start - log.walk_start), float(min(end, t[-1] + dt) - log.walk_start)]
    return m


def table3_markdown(metrics: dict, paper: bool = True) -> str:
    """Table 3's rows, ours beside the paper's."""
    lines = ["| measurement | ours: mean | ours: std | paper: mean | paper: std |", "|---|---|---|---|---|"]
    for key in ("roll", "pitch", "yaw", "height", "RH-X", "RH-Y", "RH-Z", "LF-X", "LF-Y", "LF-Z"):
        if key not in metrics:
            continue
        unit = _UNITS.get(key, "m")
        ours = metrics[key]
        pm, ps = PAPER_TABLE3[key]
        lines.append(f"| {key} | {ours['mean']:.4f} {unit} | {ours['std']:.4f} {unit} | "
                     + (f"{pm:.4f} {unit} | {ps:.4f} {unit} |" if paper else "| |"))
    return "\n".join(lines)
