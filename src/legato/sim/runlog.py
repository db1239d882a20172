"""The run log: every signal of a run, one row per 1 ms tick, and its files.

Arrays (columns named in `columns`): `controller` (the controller's own log row, its schema in
the C++ controller), `inputs` (exactly what the controller received), `qpos` and `qvel`
(MuJoCo's ground truth, joints in the model's order, as in `inputs`), `feet`, `contact_forces`,
`command`, `non_foot_contacts`. Saved as .npz (float32 on disk) or as a folder of CSV files.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np

__all__ = ["RunLog", "RunRecorder"]


@dataclasses.dataclass
class RunLog:
    """Every signal of a run, one row per control tick. Saved as .npz (numpy.load) or as a folder
    of CSV files (pandas.read_csv). Columns are documented in `columns`."""

    robot: str
    stack: str
    dt: float
    walk_start: float
    t: np.ndarray
    arrays: dict
    columns: dict
    summary: dict
    meta: dict

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.suffix == ".csv" or path.suffix == "":
            path.mkdir(parents=True, exist_ok=True)
            for name, arr in self.arrays.items():
                cols = self.columns[name]
                data = np.column_stack([self.t, arr.reshape(len(self.t), -1)])
                np.savetxt(path / f"{name}.csv", data, delimiter=",", header=",".join(["t", *cols]), comments="")
            (path / "summary.json").write_text(json.dumps(self.summary, indent=2))
            (path / "meta.json").write_text(json.dumps(self.meta, indent=2))
            return path
        # float32 on disk (7 significant digits) halves the size; t stays float64.
        np.savez_compressed(
            path, t=self.t, **{k: v.astype(np.float32) for k, v in self.arrays.items()},
            columns=json.dumps(self.columns), summary=json.dumps(self.summary), meta=json.dumps(self.meta),
        )
        return path

    @staticmethod
    def load(path: str | Path) -> RunLog:
        z = np.load(path, allow_pickle=False)
        columns = json.loads(str(z["columns"]))
        meta = json.loads(str(z["meta"]))
        return RunLog(meta["robot"], meta["stack"], meta["dt"], meta["walk_start"], z["t"],
                      {k: z[k] for k in columns}, columns, json.loads(str(z["summary"])), meta)

    def column(self, array: str, name: str) -> np.ndarray:
        return self.arrays[array][:, self.columns[array].index(name)]


class RunRecorder:
    """Preallocated arrays that a run fills tick by tick, then turns into a RunLog."""

    def __init__(self, n_ticks: int, controller_fields: list[str], joint_names: list[str], feet: list[str],
                 command_keys: tuple, n_inputs: int, nq: int, nv: int):
        nf = len(feet)
        self.arrays = {
            "controller": np.zeros((n_ticks, len(controller_fields))),
            "inputs": np.zeros((n_ticks, n_inputs)),
            "qpos": np.zeros((n_ticks, nq)),
            "qvel": np.zeros((n_ticks, nv)),
            "feet": np.zeros((n_ticks, nf * 3)),
            "contact_forces": np.zeros((n_ticks, nf * 3)),
            "command": np.zeros((n_ticks, len(command_keys))),
            "non_foot_contacts": np.zeros((n_ticks, 2)),
        }
        names = list(joint_names)
        self.columns = {
            "controller": list(controller_fields),
            "inputs": ["quat_x", "quat_y", "quat_z", "quat_w", "gyro_x", "gyro_y", "gyro_z",
                       *[f"q_{j}" for j in names], *[f"dq_{j}" for j in names], *[f"tau_{j}" for j in names],
                       "accel_x", "accel_y", "accel_z"],
            "qpos": ["base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz", *[f"q_{j}" for j in names]],
            "qvel": ["base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz", *[f"dq_{j}" for j in names]],
            "feet": [f"{f}_{c}" for f in feet for c in "xyz"],
            "contact_forces": [f"{f}_f{c}" for f in feet for c in "xyz"],
            "command": list(command_keys),
            "non_foot_contacts": ["count", "trunk"],
        }
