"""Plots of a run (matplotlib, PNG): Fig. 9's references against measurements, and the contact
forces with the gait phases."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from legato.eval.metrics import quat_wxyz_to_rpy, support_height

__all__ = ["plot_tracking", "plot_contacts"]


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_tracking(log, path, feet=None, labels=("LF", "RH"), title=None) -> Path:
    """Fig. 9: roll, pitch, yaw and height against their references (left); X, Y, Z of two feet
    relative to the base against the WPG's references (right). Ground truth from MuJoCo."""
    plt = _plt()
    if feet is None:
        feet = (log.meta["feet"][0], log.meta["feet"][-1])
    t = log.t - log.walk_start
    a, col = log.arrays, log.columns["controller"].index
    c = a["controller"]
    q = a["qpos"]
    rpy = quat_wxyz_to_rpy(q[:, 3:7])
    nf = len(log.meta["feet"])
    feet_w = a["feet"].reshape(len(t), nf, 3)
    show = t >= -1.0
    fig, axes = plt.subplots(4, 2, figsize=(13, 9), sharex=True)
    refs = [("roll", rpy[:, 0], c[:, col("roll_reference")], "rad"),
            ("pitch", rpy[:, 1], c[:, col("pitch_reference")], "rad"),
            ("yaw", np.unwrap(rpy[:, 2]), np.unwrap(c[:, col("yaw_reference")]), "rad"),
            ("height", support_height(a), c[:, col("height_reference")], "m")]
    for ax, (name, meas, ref, unit) in zip(axes[:, 0], refs, strict=True):
        ax.plot(t[show], ref[show], "--", color="tab:red", lw=1.2, label="reference")
        ax.plot(t[show], meas[show], color="tab:blue", lw=1.0, label="measured")
        ax.set_ylabel(f"{name} [{unit}]")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="upper right", fontsize=8)
    names = log.meta["feet"]
    # Right column: LF X, LF Z, RH X, RH Z (the paper's panels that change most); Y in the titles.
    panels = [(feet[0], labels[0], 0), (feet[0], labels[0], 2), (feet[1], labels[1], 0), (feet[1], labels[1], 2)]
    for ax, (foot, label, k) in zip(axes[:, 1], panels, strict=True):
        i = names.index(foot)
        rel = feet_w[:, i, k] - q[:, k]
        ref = c[:, col(f"foot_reference_{i}_{'xyz'[k]}")]
        ax.plot(t[show], ref[show], "--", color="tab:red", lw=1.2)
        ax.plot(t[show], rel[show], color="tab:blue", lw=1.0)
        ax.set_ylabel(f"{label} {'XYZ'[k]} [m]")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time after walk start [s]")
    return _save(plt, fig, path, title or f"{log.robot}, stack {log.stack}: references (dashed) and ground truth")


def plot_contacts(log, path, title=None) -> Path:
    """Vertical contact forces (MuJoCo, and the Eq. 18 estimate dashed) per foot, with the swing
    phases shaded."""
    plt = _plt()
    t = log.t - log.walk_start
    c = log.arrays["controller"]
    col = log.columns["controller"].index
    names = log.meta["feet"]
    grf = log.arrays["contact_forces"].reshape(len(t), len(names), 3)
    show = t >= -0.5
    fig, axes = plt.subplots(len(names), 1, figsize=(12, 1.9 * len(names)), sharex=True)
    for i, (ax, name) in enumerate(zip(np.atleast_1d(axes), names, strict=True)):
        swing = c[:, col(f"leg_phase_{i}")] > 0.5
        ax.fill_between(t[show], 0, 1, where=swing[show], transform=ax.get_xaxis_transform(),
                        color="tab:orange", alpha=0.25, lw=0, label="swing")
        ax.plot(t[show], grf[show, i, 2], color="tab:blue", lw=0.9, label="MuJoCo")
        ax.plot(t[show], c[show, col(f"force_estimate_{i}_z")], "--", color="tab:green", lw=0.8, label="Eq. 18")
        ax.set_ylabel(f"{name} Fz [N]")
        ax.set_ylim(bottom=-50)
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].legend(loc="upper right", fontsize=8, ncol=3)
    np.atleast_1d(axes)[-1].set_xlabel("time after walk start [s]")
    return _save(plt, fig, path, title or f"{log.robot}, stack {log.stack}: contact forces and gait phases")


def _save(plt, fig, path, title: str) -> Path:
    fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
