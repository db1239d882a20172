"""The simulated robot, apart from any controller: its MuJoCo model on a terrain, its sensors
(with noise), the disturbances applied to it, and the ground truth that only evaluation reads.

A :class:`Plant` knows nothing of the controller: ``read_sensors()`` gives what a real robot
measures, ``apply_torques(tau)`` and ``step()`` move it. This is the seam that actuation delay,
payload, friction and a real-robot bridge plug into.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from legato._checks import check_number, from_dict
from legato.errors import InvalidParameterError, ModelError
from legato.robots import RobotProfile
from legato.sim.sensors import SensorNoise, Sensors
from legato.sim.terrain import Terrain
from legato.sim.urdf_to_mjspec import RobotSimModel, SimModelOptions, build_model

__all__ = ["Disturbance", "Plant", "PlantOptions", "START_POSES"]

#: How a run starts: lying on the ground (legs folded, the profile's rest posture) or dropped
#: from 15 cm in the nominal posture.
START_POSES = ("lying", "drop")


#: Largest disturbance accepted [N], [N m], [m/s]: far beyond any push a robot could take.
MAX_FORCE, MAX_TORQUE, MAX_KICK = 1e5, 1e4, 20.0


@dataclasses.dataclass
class PlantOptions:
    """What the plant does that the controller is never told (scenario files' [plant] table)."""

    friction: float | None = None  #: ground (and feet) friction coefficient; None: the model's (0.8)
    actuation_delay: float = 0.0   #: [s] from the controller's output to the actuators (whole ticks)
    payload_kg: float = 0.0        #: mass added to the trunk at its origin, unknown to the controller

    def __post_init__(self):
        if self.friction is not None:
            check_number(self.friction, "plant friction", 0.0, strict=True)
        check_number(self.actuation_delay, "plant actuation_delay", 0.0, unit="s")
        if self.actuation_delay > 0.1:
            raise InvalidParameterError(f"plant actuation_delay must be at most 0.1 s, got {self.actuation_delay!r}")
        check_number(self.payload_kg, "plant payload_kg", 0.0, unit="kg")

    @classmethod
    def from_dict(cls, entry, where: str = "[plant]") -> PlantOptions:
        return from_dict(cls, entry or {}, where)


@dataclasses.dataclass
class Disturbance:
    """At `t` [s after the walk start]: an external wrench on the trunk (at its centre of mass,
    in W) for `duration` seconds, and/or an instantaneous change `velocity` of the trunk's linear
    velocity (W) [m/s], a kick. Checked when made."""

    t: float
    duration: float = 0.0
    force: tuple = (0.0, 0.0, 0.0)     #: [N]
    torque: tuple = (0.0, 0.0, 0.0)    #: [N m]
    velocity: tuple = (0.0, 0.0, 0.0)  #: [m/s], added to the trunk's velocity at t

    def __post_init__(self):
        where = f"disturbance at t = {self.t!r}"
        check_number(self.t, f"{where}: t")
        check_number(self.duration, f"{where}: duration", 0.0, unit="s")
        for name, bound in (("force", MAX_FORCE), ("torque", MAX_TORQUE), ("velocity", MAX_KICK)):
            v = getattr(self, name)
            try:
                arr = np.asarray(v, dtype=float)
            except (TypeError, ValueError):
                raise InvalidParameterError(f"{where}: {name} must be 3 numbers (x, y, z in W), got {v!r}") from None
            if arr.shape != (3,):
                raise InvalidParameterError(f"{where}: {name} must be 3 numbers (x, y, z in W), got {v!r}")
            if not np.all(np.isfinite(arr)) or np.abs(arr).max() > bound:
                raise InvalidParameterError(f"{where}: {name} must be finite and within +-{bound:g}, got {v!r}")
            setattr(self, name, tuple(float(x) for x in arr))
        wrench = any(self.force) or any(self.torque)
        if wrench and not self.duration > 0:
            raise InvalidParameterError(f"{where}: duration must be > 0 s for a force or a torque, got {self.duration!r}")
        if not wrench and not any(self.velocity):
            raise InvalidParameterError(f"{where}: a disturbance needs a force, a torque or a velocity")

    @classmethod
    def from_dict(cls, entry, where: str = "disturbance") -> Disturbance:
        return from_dict(cls, entry, where, required=("t",))


class Plant:
    """A robot profile's MuJoCo model on a terrain, with sensors and disturbances, at 1 kHz."""

    def __init__(self, profile: RobotProfile, joint_names: list[str], terrain: Terrain | dict | None = None,
                 start: str = "lying", seed: int = 0, noise: SensorNoise | None = None,
                 options: SimModelOptions | None = None, spec_hook=None, plant: PlantOptions | None = None):
        if start not in START_POSES:
            raise InvalidParameterError(f"start must be one of {list(START_POSES)}, got {start!r}")
        self.profile = profile
        self.joint_names = list(joint_names)
        self.terrain = terrain if isinstance(terrain, Terrain) else Terrain.from_dict(terrain)
        self.start = start
        self.seed = int(seed)
        self.rng = np.random.default_rng(self.seed)
        self.options = plant or PlantOptions()
        opts = options or SimModelOptions.from_profile(profile)
        self._model_options, self._user_hook = opts, spec_hook
        self.sim: RobotSimModel = build_model(profile.urdf, self.joint_names, profile.feet, opts,
                                              spec_hook=self._hook(spec_hook))
        self.model = self.sim.model
        self.data = mujoco.MjData(self.model)
        self.dt = float(self.model.opt.timestep)
        self.n = len(self.joint_names)
        self.nf = len(profile.feet)
        self.root_body = self.sim.root_body
        self.sensors = Sensors(self.sim.sensor_slices, self.n, noise, self.rng,
                               accel_rng=np.random.default_rng([self.seed, 1]))
        m = self.model
        self._contact_adr = np.array([[a, a + 1, a + 2] for a in (
            m.sensor_adr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, f"{f}_contact")] for f in profile.feet)])
        robot = [g for g in range(m.ngeom) if m.geom_contype[g] == 1 and m.geom_conaffinity[g] == 0]
        self._non_foot_geoms = np.array(sorted(set(robot) - set(self.sim.foot_geoms)), dtype=int)
        self._root_geoms = np.array([g for g in self._non_foot_geoms if m.geom_bodyid[g] == self.root_body], dtype=int)
        self.foot_radius = float(max(m.geom_size[g][0] for g in self.sim.foot_geoms))
        self._foot_zone = 2.0 * self.foot_radius + 0.01
        self._foot_sites = np.array(self.sim.foot_sites)
        #: qpos and qvel indices in the model's order: base (7 / 6), then the joints in
        #: `joint_names` order (MuJoCo's own joint order may differ, e.g. HyQ's LH and RF).
        self.qpos_order = np.r_[np.arange(7), self.sim.qpos_joints]
        self.qvel_order = np.r_[np.arange(6), self.sim.qvel_joints]
        if self.options.friction is not None:
            m.geom_friction[:, 0] = self.options.friction  # every geom: a contact takes the larger of two
        # Actuation delay: the command of `delay` ticks ago reaches the motors (a ring of commands).
        self.delay_ticks = int(round(self.options.actuation_delay / self.dt))
        self._commands = np.zeros((self.delay_ticks + 1, self.n))
        self._command_i = 0
        self.place()

    # ------------------------------------------------------------------ set-up
    def _hook(self, user_hook):
        def hook(spec):
            for f in self.profile.feet:
                s = spec.add_sensor(name=f"{f}_contact", type=mujoco.mjtSensor.mjSENS_CONTACT,
                                    objtype=mujoco.mjtObj.mjOBJ_GEOM, objname=f"{f}_geom")
                s.intprm = [2, 3, 1]  # data = force, reduce = netforce (global frame), one result
            self.terrain.add_to(spec)
            if self.options.payload_kg > 0:
                self._add_payload(spec)
            if user_hook is not None:
                user_hook(spec)
        return hook

    def _add_payload(self, spec) -> None:
        """A box of payload_kg on the trunk (0.4 x 0.25 x 0.1 m, uniform), fused into it."""
        root = spec.worldbody.first_body()  # the robot's root, added before any terrain or hook
        body = root.add_body(name="payload", pos=[0.0, 0.0, 0.0])
        m = self.options.payload_kg
        a, b, c = 0.4, 0.25, 0.1
        body.explicitinertial = True
        body.mass = m
        body.fullinertia = [m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12, 0, 0, 0]

    def place(self) -> None:
        """Resets the state to the start pose, just touching the ground (lying) or 15 cm above it."""
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        p = self.profile
        lying = self.start == "lying"
        posture = p.rest_posture if lying and p.rest_posture is not None else p.nominal_posture
        d.qpos[3:7] = [1, 0, 0, 0]
        d.qpos[self.sim.qpos_joints] = posture
        d.qpos[2] = 0.0
        mujoco.mj_kinematics(m, d)
        lowest = min(d.site_xpos[s][2] - m.geom_size[g][0] for s, g in zip(self.sim.foot_sites, self.sim.foot_geoms, strict=True))
        d.qpos[2] = self.terrain.start_height() - lowest + (0.001 if lying else 0.15)
        mujoco.mj_forward(m, d)
        # Lying: the trunk or the legs may reach lower than the feet; lift until nothing penetrates.
        for _ in range(20):
            dist = d.contact.dist[: d.ncon]
            if d.ncon == 0 or dist.min() >= 0.0:
                break
            d.qpos[2] += -dist.min() + 1e-4
            mujoco.mj_forward(m, d)

    def visual_model(self) -> tuple:
        """(MjModel, MjData) for drawing this plant with the URDF's visual meshes: the same bodies,
        joints, terrain and payload, the meshes as drawn-only geoms (legato.sim.meshes). Built on
        first use; pose it with `pose_visual` (the physics model is never touched)."""
        if getattr(self, "_visual", None) is None:
            opts = dataclasses.replace(self._model_options, visual_meshes=True)
            vis = build_model(self.profile.urdf, self.joint_names, self.profile.feet, opts,
                              spec_hook=self._hook(self._user_hook))
            if vis.model.nq != self.model.nq:
                raise ModelError("the visual model's joints differ from the physics model's")
            self._visual = (vis.model, mujoco.MjData(vis.model), vis)
        return self._visual[0], self._visual[1]

    def pose_visual(self, qpos=None):
        """The visual model at the physics model's state (or at `qpos`, MuJoCo's order); returns its MjData."""
        model, data = self.visual_model()
        data.qpos[:] = self.data.qpos if qpos is None else qpos
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)  # the tracking camera looks at the subtree's CoM
        mujoco.mj_camlight(model, data)
        return data

    # ------------------------------------------------------------------ the seam
    def read_sensors(self) -> tuple:
        """(quat xyzw, gyro, q, dq, tau): views of one buffer, rewritten at each call (the
        accelerometer's reading in the same buffer: `sensors.accel`)."""
        self.sensors.read(self.data.sensordata)
        return self.sensors.views

    def apply_torques(self, tau) -> None:
        """The controller's torques; with an actuation delay, those of `delay_ticks` ago act now."""
        if self.delay_ticks == 0:
            self.data.ctrl[:] = tau
            return
        self._commands[self._command_i] = tau
        self._command_i = (self._command_i + 1) % len(self._commands)
        self.data.ctrl[:] = self._commands[self._command_i]  # the oldest held

    def kick(self, velocity) -> None:
        """Adds `velocity` [m/s] to the trunk's linear velocity (W), now."""
        self.data.qvel[:3] += velocity

    def apply_wrench(self, force, torque) -> None:
        """Adds an external wrench on the trunk (W, at its centre of mass) [N], [N m]."""
        self.data.xfrc_applied[self.root_body, :3] += force
        self.data.xfrc_applied[self.root_body, 3:] += torque

    def step(self) -> None:
        mujoco.mj_step(self.model, self.data)

    #: MuJoCo's warnings that end a run: the simulation became unstable and MuJoCo reset it, or
    #: it was handed non-finite state or controls.
    FATAL_WARNINGS = ("mjWARN_BADQACC", "mjWARN_BADQPOS", "mjWARN_BADQVEL", "mjWARN_BADCTRL")

    def warnings(self) -> dict:
        """MuJoCo's warning counters that are not zero, by name."""
        out = {}
        for name, w in mujoco.mjtWarning.__members__.items():
            if name == "mjNWARNING":
                continue
            n = int(self.data.warning[int(w)].number)
            if n:
                out[name] = n
        return out

    def failure(self) -> str | None:
        """Why the simulation can no longer be trusted (a fatal MuJoCo warning), or None."""
        bad = {k: v for k, v in self.warnings().items() if k in self.FATAL_WARNINGS}
        if not bad:
            return None
        words = {"mjWARN_BADQACC": "unstable accelerations, MuJoCo reset the state",
                 "mjWARN_BADQPOS": "non-finite or huge positions", "mjWARN_BADQVEL": "non-finite or huge velocities",
                 "mjWARN_BADCTRL": "non-finite controls"}
        return "MuJoCo: " + "; ".join(f"{words[k]} ({k})" for k in bad)

    # ------------------------------------------------------------------ ground truth
    def contact_forces(self) -> np.ndarray:
        """Contact force on each foot from MuJoCo, in W [N] (nf x 3)."""
        return -self.data.sensordata[self._contact_adr]

    def feet_positions(self) -> np.ndarray:
        """Foot positions in W [m] (nf x 3)."""
        return self.data.site_xpos[self._foot_sites]

    def qpos(self) -> np.ndarray:
        """Base position, quaternion (w, x, y, z), then the joints in the model's order."""
        return self.data.qpos[self.qpos_order]

    def qvel(self) -> np.ndarray:
        """Base linear velocity (W), angular velocity (base frame), joints in the model's order."""
        return self.data.qvel[self.qvel_order]

    def record_state(self, qpos: np.ndarray, qvel: np.ndarray, feet: np.ndarray, forces: np.ndarray) -> None:
        """The ground truth of this tick into preallocated rows (qpos, qvel, feet nf*3, forces nf*3),
        without allocating: the run log's per-tick path."""
        d = self.data
        np.take(d.qpos, self.qpos_order, out=qpos)
        np.take(d.qvel, self.qvel_order, out=qvel)
        np.take(d.site_xpos, self._foot_sites, axis=0, out=feet.reshape(self.nf, 3))
        np.take(d.sensordata, self._contact_adr, out=forces.reshape(self.nf, 3))
        np.negative(forces, out=forces)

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
        other = np.isin(geoms, self._non_foot_geoms).any(axis=1)
        if not other.any():
            return 0
        # A leg's own geometry right at the foot (HyQ's shank cylinder ends at the foot sphere's
        # centre) touches when the sphere sinks a few mm into the soft contact: that is the foot.
        pos = d.contact.pos[: d.ncon][other]
        feet = d.site_xpos[self._foot_sites]
        dist = np.linalg.norm(pos[:, None, :] - feet[None, :, :], axis=2).min(axis=1)
        return int((dist > self._foot_zone).sum())


class DisturbanceSchedule:
    """Applies and releases disturbances at their ticks (times relative to the walk start)."""

    def __init__(self, disturbances, walk_start: float, dt: float):
        events = []  # (tick, order, force, torque, velocity)
        zero = np.zeros(3)
        for d in disturbances or []:
            force, torque = np.asarray(d.force, float), np.asarray(d.torque, float)
            start = int(round((walk_start + d.t) / dt))
            if any(d.force) or any(d.torque):
                end = int(round((walk_start + d.t + d.duration) / dt))
                events += [(start, 0, force, torque, zero), (end, 1, -force, -torque, zero)]
            if any(d.velocity):
                events.append((start, 0, zero, zero, np.asarray(d.velocity, float)))
        self._events = sorted(events, key=lambda e: (e[0], e[1]))
        self._i = 0
        self.next_tick = self._events[0][0] if self._events else None  #: the next event's tick

    def apply_due(self, plant: Plant, tick: int) -> None:
        while self._i < len(self._events) and self._events[self._i][0] <= tick:
            _, _, force, torque, velocity = self._events[self._i]
            if any(velocity):
                plant.kick(velocity)
            else:
                plant.apply_wrench(force, torque)
            self._i += 1
        self.next_tick = self._events[self._i][0] if self._i < len(self._events) else None
