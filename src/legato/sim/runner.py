"""Closed-loop simulation: the C++ locomotion controller driving a MuJoCo model at 1 kHz.

The controller sees only simulated sensors (IMU quaternion and gyro, joint encoders, the applied
joint torques), optionally with noise and bias. Ground truth (base pose and velocity, feet, contact
forces from MuJoCo) is logged beside the controller's own estimates, for evaluation only.

A run: the robot starts lying on the ground (legs folded, the profile's rest posture) or dropped in
its nominal posture; the controller stands it up, then walks from ``walk_start`` on, following a
:class:`CommandSchedule`. Runs are deterministic for a given seed.
"""
from __future__ import annotations

import dataclasses
import json
import math
import time
import tomllib
from pathlib import Path

import numpy as np

import mujoco

from legato.errors import InvalidParameterError, UnknownNameError
from legato.locomotion import command as make_command
from legato.locomotion import make_locomotion
from legato.metrics import base_velocity_horizontal, quat_wxyz_to_rpy, support_height  # noqa: F401 (re-exported)
from legato.robots import load_robot
from legato.sim.model import RobotSimModel, SimModelOptions, build_model

__all__ = ["SensorNoise", "CommandPoint", "CommandSchedule", "Disturbance", "Simulation", "RunLog", "load_commands"]

_COMMAND_KEYS = ("vx", "vy", "yaw_rate", "roll", "pitch", "yaw", "height", "step_height")


@dataclasses.dataclass
class SensorNoise:
    """Standard deviations of white noise per sample, and constant biases drawn once per run."""

    gyro_std: float = 0.0        #: [rad/s]
    gyro_bias_std: float = 0.0   #: [rad/s], the bias of each axis ~ N(0, std)
    orientation_std: float = 0.0  #: [rad], a small random rotation of the IMU quaternion
    q_std: float = 0.0           #: [rad]
    dq_std: float = 0.0          #: [rad/s]
    tau_std: float = 0.0         #: [N m]

    @classmethod
    def realistic(cls) -> "SensorNoise":
        """Orders of magnitude of a tactical-grade IMU and 16-bit encoders."""
        return cls(gyro_std=0.005, gyro_bias_std=0.002, orientation_std=0.002, q_std=1e-4,
                   dq_std=0.01, tau_std=0.5)

    def any(self) -> bool:
        return any(v > 0 for v in dataclasses.astuple(self))


@dataclasses.dataclass
class CommandPoint:
    """From time `t` on (seconds after the walk start), the fields that are not None apply."""

    t: float
    vx: float | None = None
    vy: float | None = None
    yaw_rate: float | None = None
    roll: float | None = None
    pitch: float | None = None
    yaw: float | None = None
    height: float | None = None
    step_height: float | None = None
    gait: str | None = None
    cycle_time: float | None = None
    duty_factor: float | None = None
    walk: bool | None = None
    stand_down: bool = False


@dataclasses.dataclass
class Disturbance:
    """An external wrench on the trunk (at its centre of mass, in W) from `t` [s after the walk
    start] for `duration` seconds."""

    t: float
    duration: float
    force: tuple = (0.0, 0.0, 0.0)   #: [N]
    torque: tuple = (0.0, 0.0, 0.0)  #: [N m]


class CommandSchedule:
    """A timed command sequence. Each point changes only the fields it sets."""

    def __init__(self, points: list[CommandPoint] | None = None):
        self.points = sorted(points or [], key=lambda p: p.t)
        for p in self.points:
            if not math.isfinite(p.t):
                raise InvalidParameterError(f"command time must be finite, got {p.t}")
        self.reset()

    def reset(self) -> None:
        self._next = 0
        self.state = {k: 0.0 for k in _COMMAND_KEYS}
        self.state["height"] = -1.0
        self.state["step_height"] = -1.0

    @classmethod
    def constant(cls, gait: str = "trot", **values) -> "CommandSchedule":
        return cls([CommandPoint(t=0.0, gait=gait, walk=True, **values)])

    def next_time(self) -> float:
        return self.points[self._next].t if self._next < len(self.points) else math.inf

    def apply_due(self, ctrl, t: float) -> bool:
        """Applies the points with time <= t to the controller; True if any was applied."""
        applied = False
        while self._next < len(self.points) and self.points[self._next].t <= t + 1e-12:
            p = self.points[self._next]
            self._next += 1
            applied = True
            for k in _COMMAND_KEYS:
                v = getattr(p, k)
                if v is not None:
                    self.state[k] = float(v)
            s = self.state
            ctrl.set_command(make_command(s["vx"], s["vy"], s["yaw_rate"], s["roll"], s["pitch"], s["yaw"],
                                          s["height"], s["step_height"]))
            if p.gait is not None:
                ctrl.set_gait(p.gait)
            if p.cycle_time is not None or p.duty_factor is not None:
                g = ctrl.gait
                ctrl.set_gait_timing(p.cycle_time or g.cycle_time, p.duty_factor or g.duty_factor)
            if p.walk is True:
                ctrl.start_walking()
            elif p.walk is False:
                ctrl.stop_walking()
            if p.stand_down:
                ctrl.stand_down()
        return applied


def load_commands(path: str | Path) -> CommandSchedule:
    """A command file: TOML (``[[command]]`` tables) or JSON (a list of objects), each with a time
    ``t`` [s after the walk start] and any of vx, vy, yaw_rate, roll, pitch, yaw, height,
    step_height, gait, cycle_time, duty_factor, walk, stand_down."""
    path = Path(path)
    text = path.read_text()
    if path.suffix == ".json":
        entries = json.loads(text)
    else:
        entries = tomllib.loads(text).get("command", [])
    fields = {f.name for f in dataclasses.fields(CommandPoint)}
    points = []
    for i, e in enumerate(entries):
        unknown = set(e) - fields
        if unknown:
            raise UnknownNameError(f"{path.name}: command {i} has unknown keys {sorted(unknown)}; "
                                   f"known keys are {sorted(fields)}")
        if "t" not in e:
            raise InvalidParameterError(f"{path.name}: command {i} has no time 't'")
        points.append(CommandPoint(**e))
    return CommandSchedule(points)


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
    def load(path: str | Path) -> "RunLog":
        z = np.load(path, allow_pickle=False)
        columns = json.loads(str(z["columns"]))
        meta = json.loads(str(z["meta"]))
        return RunLog(meta["robot"], meta["stack"], meta["dt"], meta["walk_start"], z["t"],
                      {k: z[k] for k in columns}, columns, json.loads(str(z["summary"])), meta)

    def column(self, array: str, name: str) -> np.ndarray:
        return self.arrays[array][:, self.columns[array].index(name)]



class Simulation:
    """A robot, its MuJoCo model and its locomotion controller, stepped together at 1 kHz."""

    def __init__(self, robot: str = "hyq", stack: str = "S1", backend: str = "activeset", seed: int = 0,
                 noise: SensorNoise | None = None, start: str = "lying", spec_hook=None,
                 model_options: SimModelOptions | None = None, terrain=None, **controller_overrides):
        from legato.sim.terrain import Terrain

        self.terrain = terrain if isinstance(terrain, Terrain) else Terrain.from_dict(terrain)
        self.robot_model, self.profile = load_robot(robot)
        self.robot = self.profile.name
        self.stack = str(stack).upper()
        self.ctrl = make_locomotion(self.profile, stack=self.stack, backend=backend, **controller_overrides)
        opts = model_options or SimModelOptions(armature=float(self.profile.locomotion.get("armature", 0.0)))
        self.sim: RobotSimModel = build_model(self.profile.urdf, list(self.robot_model.joint_names),
                                              self.profile.feet, opts, spec_hook=self._hook(spec_hook))
        self.model = self.sim.model
        self.data = mujoco.MjData(self.model)
        self.dt = self.model.opt.timestep
        if abs(self.dt - self.ctrl.parameters.dt) > 1e-12:
            raise InvalidParameterError(f"simulation timestep {self.dt} differs from the controller's {self.ctrl.parameters.dt}")
        if start not in ("lying", "drop"):
            raise InvalidParameterError(f"start must be 'lying' or 'drop', got {start!r}")
        self.start = start
        self.seed = int(seed)
        self.rng = np.random.default_rng(self.seed)
        self.noise = noise or SensorNoise()
        self._noisy = self.noise.any()  # once: read_sensors runs every tick
        self.gyro_bias = self.rng.normal(0.0, self.noise.gyro_bias_std, 3) if self.noise.gyro_bias_std > 0 else np.zeros(3)
        self.n = self.robot_model.n_joints
        self.nf = self.robot_model.n_feet
        self._ran = False
        self._trunk_geoms = self._non_foot_geoms()
        self._root_geoms = np.array([g for g in self._trunk_geoms
                                     if self.model.geom_bodyid[g] == self.sim.root_body], dtype=int)
        self.foot_radius = float(max(self.model.geom_size[g][0] for g in self.sim.foot_geoms))
        self._foot_zone = 2.0 * self.foot_radius + 0.01
        self._place_robot()

    # ------------------------------------------------------------------ set-up
    def _hook(self, user_hook):
        def hook(spec):
            for f in self.profile.feet:
                s = spec.add_sensor(name=f"{f}_contact", type=mujoco.mjtSensor.mjSENS_CONTACT,
                                    objtype=mujoco.mjtObj.mjOBJ_GEOM, objname=f"{f}_geom")
                s.intprm = [2, 3, 1]  # data = force, reduce = netforce (global frame), one result
            self.terrain.add_to(spec)
            if user_hook is not None:
                user_hook(spec)
        return hook

    def _non_foot_geoms(self) -> np.ndarray:
        m = self.model
        robot = [g for g in range(m.ngeom) if m.geom_contype[g] == 1 and m.geom_conaffinity[g] == 0]
        return np.array(sorted(set(robot) - set(self.sim.foot_geoms)), dtype=int)

    def _place_robot(self) -> None:
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        qpos_j = self.sim.qpos_joints
        if self.start == "lying":
            posture = self.profile.rest_posture if self.profile.rest_posture is not None else self.profile.nominal_posture
        else:
            posture = self.profile.nominal_posture
        d.qpos[3:7] = [1, 0, 0, 0]
        d.qpos[qpos_j] = posture
        d.qpos[2] = 0.0
        mujoco.mj_kinematics(m, d)
        # The lowest point of any robot geom's bounding sphere-ish: feet spheres and the trunk.
        lowest = min(d.site_xpos[s][2] - m.geom_size[g][0] for s, g in zip(self.sim.foot_sites, self.sim.foot_geoms))
        d.qpos[2] = -lowest + (0.001 if self.start == "lying" else 0.15)
        mujoco.mj_forward(m, d)
        # Lying: the trunk or the legs may reach lower than the feet; lift until nothing penetrates.
        for _ in range(20):
            dist = d.contact.dist[: d.ncon]
            if d.ncon == 0 or dist.min() >= 0.0:
                break
            d.qpos[2] += -dist.min() + 1e-4
            mujoco.mj_forward(m, d)
        sl = self.sim.sensor_slices
        self._quat_idx = np.array([sl["quat"].start + 1, sl["quat"].start + 2, sl["quat"].start + 3, sl["quat"].start])
        self._gyro_sl, self._q_sl, self._dq_sl, self._tau_sl = sl["gyro"], sl["q"], sl["dq"], sl["tau"]
        n = self.n
        self.inputs = np.zeros(7 + 3 * n)  # quat xyzw, gyro, q, dq, tau: the controller's only inputs
        self._views = (self.inputs[0:4], self.inputs[4:7], self.inputs[7:7 + n], self.inputs[7 + n:7 + 2 * n],
                       self.inputs[7 + 2 * n:])
        self._contact_adr = [m.sensor_adr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, f"{f}_contact")]
                             for f in self.profile.feet]

    def read_sensors(self) -> None:
        sd = self.data.sensordata
        quat, gyro, q, dq, tau = self._views
        np.take(sd, self._quat_idx, out=quat)
        gyro[:] = sd[self._gyro_sl]
        q[:] = sd[self._q_sl]
        dq[:] = sd[self._dq_sl]
        tau[:] = sd[self._tau_sl]
        nz = self.noise
        if self._noisy:
            rng = self.rng
            if nz.orientation_std > 0:
                dtheta = rng.normal(0.0, nz.orientation_std, 3)
                dq_ = np.concatenate([0.5 * dtheta, [1.0]])
                quat[:] = _quat_mul_xyzw(quat, dq_ / np.linalg.norm(dq_))
            gyro += self.gyro_bias + (rng.normal(0.0, nz.gyro_std, 3) if nz.gyro_std > 0 else 0.0)
            if nz.q_std > 0:
                q += rng.normal(0.0, nz.q_std, self.n)
            if nz.dq_std > 0:
                dq += rng.normal(0.0, nz.dq_std, self.n)
            if nz.tau_std > 0:
                tau += rng.normal(0.0, nz.tau_std, self.n)

    def ground_contact_forces(self) -> np.ndarray:
        """Ground-truth contact force on each foot from MuJoCo, in W [N] (nf x 3)."""
        sd = self.data.sensordata
        return -np.array([sd[a:a + 3] for a in self._contact_adr])

    def trunk_contacts(self) -> int:
        """How many contacts the trunk (the root body's geoms) has with the world."""
        d = self.data
        if d.ncon == 0:
            return 0
        return int(np.isin(d.contact.geom[: d.ncon], self._root_geoms).any(axis=1).sum())

    def non_foot_contacts(self) -> int:
        """How many of the robot's contacts with the world involve something other than a foot."""
        d = self.data
        if d.ncon == 0:
            return 0
        geoms = d.contact.geom[: d.ncon]
        other = np.isin(geoms, self._trunk_geoms).any(axis=1)
        if not other.any():
            return 0
        # A leg's own geometry right at the foot (HyQ's shank cylinder ends at the foot sphere's
        # centre) touches when the sphere sinks a few mm into the soft contact: that is the foot.
        pos = d.contact.pos[: d.ncon][other]
        feet = d.site_xpos[self.sim.foot_sites]
        dist = np.linalg.norm(pos[:, None, :] - feet[None, :, :], axis=2).min(axis=1)
        return int((dist > self._foot_zone).sum())

    # ------------------------------------------------------------------ running
    def run(self, duration: float, schedule: CommandSchedule | None = None, walk_start: float = 3.0,
            stand_up_at: float = 0.2, log: bool = True, progress=None, viewer=None,
            disturbances=None) -> RunLog:
        """Simulates stand-up, then `duration` seconds from `walk_start` on under `schedule`
        (times relative to the walk start). Returns the log and the summary."""
        if not (duration > 0):
            raise InvalidParameterError(f"duration must be > 0 s, got {duration}")
        if self._ran:
            raise InvalidParameterError("a Simulation runs once (the controller keeps its state); make a new one")
        self._ran = True
        schedule = schedule or CommandSchedule.constant("trot")
        schedule.reset()
        m, d, ctrl = self.model, self.data, self.ctrl
        total = walk_start + duration
        n_ticks = int(round(total / self.dt))
        nf = self.nf
        fields = list(ctrl.log_fields())
        ctrl_log = np.zeros((n_ticks, len(fields))) if log else None
        inputs_log = np.zeros((n_ticks, self.inputs.size)) if log else None
        qpos_log = np.zeros((n_ticks, m.nq)) if log else None
        qvel_log = np.zeros((n_ticks, m.nv)) if log else None
        feet_log = np.zeros((n_ticks, nf, 3)) if log else None
        grf_log = np.zeros((n_ticks, nf, 3)) if log else None
        cmd_log = np.zeros((n_ticks, 8)) if log else None
        bad_contacts = np.zeros(n_ticks, dtype=np.int32)
        trunk_contacts = np.zeros(n_ticks, dtype=np.int32)
        row = np.zeros(len(fields))
        total_col = fields.index("time_total_us")
        quat, gyro, q, dq, tau = self._views
        ctrl_arr = d.ctrl
        sites = np.array(self.sim.foot_sites)
        contact_rows = np.array([[a, a + 1, a + 2] for a in self._contact_adr])
        sd = d.sensordata
        step = mujoco.mj_step
        update = ctrl.update
        cmd_keys = _COMMAND_KEYS
        walk_tick = int(round(walk_start / self.dt))
        stand_tick = int(round(stand_up_at / self.dt))
        wall0 = time.perf_counter()
        ctrl_times = np.zeros(n_ticks)
        report_every = max(1, int(round(1.0 / self.dt)))
        # External wrenches on the trunk: (start tick, end tick, force W [N], torque W [N m]).
        pushes = sorted((int(round((walk_start + dist.t) / self.dt)), int(round((walk_start + dist.t + dist.duration) / self.dt)),
                         np.asarray(dist.force, float), np.asarray(dist.torque, float)) for dist in (disturbances or []))
        push_events = sorted([(a_, 0, i) for i, (a_, _, _, _) in enumerate(pushes)] + [(b_, 1, i) for i, (_, b_, _, _) in enumerate(pushes)])
        next_push = push_events[0][0] if push_events else -1
        push_i = 0
        root = self.sim.root_body
        for k in range(n_ticks):
            if k == stand_tick:
                ctrl.stand_up()
            if k == next_push:
                while push_i < len(push_events) and push_events[push_i][0] == k:
                    _, kind, i = push_events[push_i]
                    sign = 1.0 if kind == 0 else -1.0
                    d.xfrc_applied[root, :3] += sign * pushes[i][2]
                    d.xfrc_applied[root, 3:] += sign * pushes[i][3]
                    push_i += 1
                next_push = push_events[push_i][0] if push_i < len(push_events) else -1
            if k >= walk_tick and schedule.next_time() <= (k - walk_tick) * self.dt + 1e-12:
                schedule.apply_due(ctrl, (k - walk_tick) * self.dt)
            self.read_sensors()
            out = update(quat, gyro, q, dq, tau)
            ctrl_arr[:] = out
            if log:
                ctrl.write_log(row)
                ctrl_log[k] = row
                inputs_log[k] = self.inputs
                qpos_log[k] = d.qpos
                qvel_log[k] = d.qvel
                feet_log[k] = d.site_xpos[sites]
                grf_log[k] = -sd[contact_rows]
                st = schedule.state
                cmd_log[k] = [st[c] for c in cmd_keys]
            # The tick's time: from the row just written, or (not logging) from the controller.
            ctrl_times[k] = row[total_col] if log else ctrl.timings.total_us
            if k % 10 == 0 and d.ncon:
                bad_contacts[k] = self.non_foot_contacts()
                trunk_contacts[k] = self.trunk_contacts()
            step(m, d)
            if viewer is not None:
                viewer(self, k)
            if progress is not None and k % report_every == 0:
                progress(k * self.dt, total)
        wall = time.perf_counter() - wall0
        t = np.arange(n_ticks) * self.dt
        controller_columns = {"controller": fields}
        arrays = {}
        columns = {}
        if log:
            names = self.robot_model.joint_names
            arrays = {
                "controller": ctrl_log,
                "inputs": inputs_log,
                "qpos": qpos_log,
                "qvel": qvel_log,
                "feet": feet_log.reshape(n_ticks, -1),
                "contact_forces": grf_log.reshape(n_ticks, -1),
                "command": cmd_log,
                "non_foot_contacts": np.column_stack([bad_contacts, trunk_contacts]).astype(float),
            }
            feet = self.profile.feet
            columns = {
                **controller_columns,
                "inputs": ["quat_x", "quat_y", "quat_z", "quat_w", "gyro_x", "gyro_y", "gyro_z",
                           *[f"q_{j}" for j in names], *[f"dq_{j}" for j in names], *[f"tau_{j}" for j in names]],
                "qpos": ["base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz", *[f"q_{j}" for j in names]],
                "qvel": ["base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz", *[f"dq_{j}" for j in names]],
                "feet": [f"{f}_{c}" for f in feet for c in "xyz"],
                "contact_forces": [f"{f}_f{c}" for f in feet for c in "xyz"],
                "command": list(cmd_keys),
                "non_foot_contacts": ["count", "trunk"],
            }
        meta = {
            "robot": self.robot, "stack": self.stack, "dt": self.dt, "walk_start": walk_start,
            "seed": self.seed, "noise": dataclasses.asdict(self.noise), "start": self.start,
            "duration": duration, "joint_names": list(self.robot_model.joint_names), "feet": list(self.profile.feet),
            "mujoco": mujoco.__version__, "legato": _legato_version(),
            "replaced_meshes": self.sim.replaced_meshes, "dropped_inertials": self.sim.dropped_inertials,
            "repaired_inertials": self.sim.repaired_inertials,
            "terrain": self.terrain.to_dict(),
        }
        summary = summarize(t, arrays, columns, walk_start, self.dt, ctrl_times, bad_contacts, wall, ctrl) if log else {
            "wall_s": wall, "real_time_factor": total / wall,
        }
        return RunLog(self.robot, self.stack, self.dt, walk_start, t, arrays, columns, summary, meta)


def _legato_version() -> str:
    try:
        from importlib.metadata import version
        return version("legato")
    except Exception:  # pragma: no cover
        return "unknown"


def _quat_mul_xyzw(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ])


def summarize(t, arrays, columns, walk_start, dt, ctrl_times, bad_contacts, wall, ctrl) -> dict:
    """The run's summary: motion against command over the walking phase (ground truth)."""
    qpos, qvel, cmd = arrays["qpos"], arrays["qvel"], arrays["command"]
    c = arrays["controller"]
    col = columns["controller"].index
    rpy = quat_wxyz_to_rpy(qpos[:, 3:7])
    walk = t >= walk_start
    # Skip the first second of walking: the command ramps in and the first steps start.
    steady = t >= walk_start + min(1.0, 0.25 * (t[-1] - walk_start))
    vx_h, vy_h, wz = base_velocity_horizontal(qpos, qvel)
    i0 = np.argmax(walk)
    disp = qpos[-1, :2] - qpos[i0, :2]
    ref_r, ref_p = c[:, col("roll_reference")], c[:, col("pitch_reference")]
    # A fall: roll or pitch beyond 1 rad, or the trunk touching the ground (issue 4's definition).
    trunk = arrays["non_foot_contacts"][:, 1]
    tipped = (np.abs(rpy[:, 0]) > 1.0) | (np.abs(rpy[:, 1]) > 1.0)
    fall_ticks = np.nonzero((tipped | (trunk > 0)) & walk)[0]
    falls = fall_ticks.size > 0
    trunk_contact_ticks = int((bad_contacts[walk] > 0).sum())
    stand_ok = (c[:, col("mode")] == 2) | (c[:, col("mode")] == 3)  # Standing or Walking
    height_err = support_height(arrays) - c[:, col("height_reference")]
    height_err = np.where(np.isfinite(height_err), height_err, 0.0)

    def stats(x):
        return {"mean": float(np.mean(x)), "mean_abs": float(np.mean(np.abs(x))), "max_abs": float(np.max(np.abs(x)))}

    mean_cmd = cmd[steady].mean(axis=0)
    s = {
        "duration_walking_s": float(t[-1] - walk_start + dt),
        "distance_m": float(np.linalg.norm(disp)),
        "displacement_xy_m": [float(disp[0]), float(disp[1])],
        "mean_velocity": {"vx": float(vx_h[steady].mean()), "vy": float(vy_h[steady].mean()),
                          "yaw_rate": float(wz[steady].mean())},
        "mean_command": {"vx": float(mean_cmd[0]), "vy": float(mean_cmd[1]), "yaw_rate": float(mean_cmd[2])},
        "roll_error_rad": stats(rpy[steady, 0] - ref_r[steady]),
        "pitch_error_rad": stats(rpy[steady, 1] - ref_p[steady]),
        "max_abs_roll_rad": float(np.abs(rpy[walk, 0]).max()),
        "max_abs_pitch_rad": float(np.abs(rpy[walk, 1]).max()),
        "height_error_m": stats(height_err[steady]),
        "fell": bool(falls),
        "fall_time_s": float(t[fall_ticks[0]] - walk_start) if falls else None,
        "non_foot_contact_ticks": trunk_contact_ticks,
        "trunk_contact_ticks": int((trunk[walk] > 0).sum()),
        "stood_up": bool(stand_ok[walk].all()),
        "late_touchdowns": int(ctrl.late_touchdowns),
        "touchdowns": int(ctrl.touchdowns),
        "saturated_ticks": int(ctrl.saturated_ticks),
        "wbc_failed_ticks": int(((c[:, col("wbc_status")] == 2) & (c[:, col("mode")] != 0)).sum()),
        "wbc_degraded_ticks": int(((c[:, col("wbc_status")] == 1) & (c[:, col("mode")] != 0)).sum()),
        "controller_us": {"median": float(np.median(ctrl_times[walk])), "p99": float(np.percentile(ctrl_times[walk], 99)),
                          "max": float(ctrl_times[walk].max())},
        "wall_s": float(wall),
        "real_time_factor": float((t[-1] + dt) / wall),
    }
    return s
