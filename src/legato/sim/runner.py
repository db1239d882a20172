"""Closed-loop simulation: a locomotion controller driving a simulated robot at 1 kHz.

:class:`Simulation` joins a :class:`~legato.sim.plant.Plant` (the MuJoCo robot, its sensors,
noise and disturbances) and a controller at one seam: each tick the plant's sensor readings go
in, the controller's torques come out. The controller sees only those readings; ground truth is
logged beside its own estimates, for evaluation only.

A run: the robot starts lying on the ground (legs folded, the profile's rest posture) or dropped
in its nominal posture; the controller stands it up, then walks from ``walk_start`` on, following
a :class:`CommandSchedule`. Runs are deterministic for a given seed.
"""

from __future__ import annotations

import dataclasses
import time

import mujoco
import numpy as np

from legato._checks import check_number
from legato.errors import InvalidParameterError
from legato.eval.metrics import base_velocity_horizontal, quat_wxyz_to_rpy, support_height
from legato.eval.summary import joint_ranges, summarize
from legato.locomotion import make_locomotion
from legato.robots import RobotProfile, load_robot
from legato.sim.commands import COMMAND_KEYS, CommandPoint, CommandSchedule, load_commands
from legato.sim.plant import Disturbance, DisturbanceSchedule, Plant, PlantOptions
from legato.sim.runlog import RunLog, RunRecorder
from legato.sim.sensors import SensorNoise
from legato.sim.terrain import Terrain
from legato.sim.urdf_to_mjspec import SimModelOptions

#: The longest run [s]: a day of simulated time (its log would not fit in memory long before).
MAX_DURATION_S = 86400.0

__all__ = ["Simulation", "SensorNoise", "CommandPoint", "CommandSchedule", "Disturbance", "PlantOptions", "RunLog",
           "load_commands", "base_velocity_horizontal", "quat_wxyz_to_rpy", "support_height"]


class Simulation:
    """A robot's plant and a locomotion controller, stepped together at 1 kHz.

    `controller` is any LocomotionController for the robot (``legato.make_locomotion(...)``);
    without one, the profile's default is built, with `stack` and `backend`.
    """

    def __init__(self, robot: str | RobotProfile = "hyq", controller=None, *, stack: str | None = None,
                 backend: str | None = None, seed: int = 0, noise: SensorNoise | None = None,
                 start: str = "lying", terrain: Terrain | dict | None = None,
                 model_options: SimModelOptions | None = None, spec_hook=None,
                 plant: PlantOptions | dict | None = None):
        self.robot_model, self.profile = load_robot(robot)
        self.robot = self.profile.name
        if controller is None:
            controller = make_locomotion(self.profile, stack=stack or "S1", backend=backend or "activeset")
        else:
            if stack is not None and str(stack).upper() != controller.stack:
                raise InvalidParameterError(f"stack {stack!r} differs from the controller's {controller.stack!r}")
            if backend is not None and backend != controller.wbc.backend:
                raise InvalidParameterError(f"backend {backend!r} differs from the controller's {controller.wbc.backend!r}")
            if list(controller.model.joint_names) != list(self.robot_model.joint_names):
                raise InvalidParameterError(f"the controller is not for {self.robot}: its joints are "
                                            f"{list(controller.model.joint_names)}")
        self.ctrl = controller
        self.stack = controller.stack
        plant = plant if isinstance(plant, PlantOptions) or plant is None else PlantOptions.from_dict(plant)
        self.plant = Plant(self.profile, list(self.robot_model.joint_names), terrain=terrain, start=start,
                           seed=seed, noise=noise, options=model_options, spec_hook=spec_hook, plant=plant)
        if abs(self.plant.dt - controller.parameters.dt) > 1e-12:
            raise InvalidParameterError(f"simulation timestep {self.plant.dt} differs from the controller's "
                                        f"{controller.parameters.dt}")
        self._ran = False

    # The plant's pieces, for viewers, video and scripts.
    model = property(lambda self: self.plant.model)
    data = property(lambda self: self.plant.data)
    dt = property(lambda self: self.plant.dt)
    terrain = property(lambda self: self.plant.terrain)
    seed = property(lambda self: self.plant.seed)
    noise = property(lambda self: self.plant.sensors.noise)
    start = property(lambda self: self.plant.start)

    def __repr__(self) -> str:
        return f"Simulation(robot={self.robot!r}, stack={self.stack!r}, terrain={self.terrain.kind!r}, seed={self.seed})"

    def _run_cpp(self, n_ticks, stand_tick, walk_tick, report_every, pushes, schedule, command_row, cmd_log,
                 logs, log, progress, events):
        """The ticks of run() in C++ (legato._core._SimLoop), events between segments as in the Python loop.
        Returns (ticks run, failure or None)."""
        from legato import _core

        plant, ctrl, dt = self.plant, self.ctrl, self.dt
        sens = plant.sensors
        sl = plant.sim.sensor_slices
        rng_span = lambda sl_: np.arange(sl_.start, sl_.stop, dtype=np.int64)  # noqa: E731
        layout = {
            "quat": sens._quat_idx.astype(np.int64), "gyro": rng_span(sl["gyro"]), "accel": rng_span(sl["accel"]),
            "q": rng_span(sl["q"]),
            "dq": rng_span(sl["dq"]), "tau": rng_span(sl["tau"]),
            "contact_adr": plant._contact_adr.reshape(-1).astype(np.int64),
            "qpos_order": plant.qpos_order.astype(np.int64), "qvel_order": plant.qvel_order.astype(np.int64),
            "foot_sites": plant._foot_sites.astype(np.int64), "non_foot_geoms": plant._non_foot_geoms.astype(np.int64),
            "root_geoms": plant._root_geoms.astype(np.int64), "foot_zone": float(plant._foot_zone),
        }
        loop = _core._SimLoop(self.model._address, self.data._address, _libmujoco(), ctrl, layout)
        nz = sens.noise
        std = np.array([nz.orientation_std, nz.gyro_std, nz.q_std, nz.dq_std, nz.tau_std], dtype=float)
        if sens._noisy:  # the standard normals Sensors.read would draw, tick by tick, in its order
            cols = 3 * (std[0] > 0) + 3 * (std[1] > 0) + sens.n * int((std[2:] > 0).sum())
            noise = sens.rng.standard_normal((n_ticks, int(cols)))
        else:
            noise = np.zeros((0, 0))
        bias = np.ascontiguousarray(sens.gyro_bias, dtype=float)
        accel_noise = sens.accel_noise(n_ticks)
        ring, ring_i = plant._commands, plant._command_i
        k, failure = 0, None
        while k < n_ticks:
            events(k)
            end = min(n_ticks, _schedule_tick(schedule, k, walk_tick, dt, n_ticks))
            if stand_tick > k:
                end = min(end, stand_tick)
            if pushes.next_tick is not None:
                end = min(end, max(pushes.next_tick, k + 1))
            if progress is not None:
                end = min(end, -(-k // report_every) * report_every + 1)
            done, ring_i = loop.run(k, end, logs, noise, std, bias, accel_noise, ring, ring_i, log)
            if cmd_log is not None:
                cmd_log[k:done] = command_row
            if done < end:  # MuJoCo reset the state
                failure = plant.failure() or "MuJoCo reset the simulation"
                k = done
                break
            if progress is not None and (done - 1) % report_every == 0:
                progress((done - 1) * dt, n_ticks * dt)
            k = done
        plant._command_i = ring_i
        return k, failure

    def run(self, duration: float, schedule: CommandSchedule | None = None, walk_start: float = 3.0,
            stand_up_at: float = 0.2, log: bool = True, progress=None, viewer=None,
            disturbances=None, loop: str = "auto") -> RunLog:
        """Simulates stand-up, then `duration` seconds from `walk_start` on under `schedule`
        (times relative to the walk start). Returns the log and the summary. Every argument,
        command and disturbance is checked before the first tick. A MuJoCo failure (an unstable
        simulation that MuJoCo resets) ends the run there: the log stops at that tick and the
        summary says `failed` with the reason.

        `loop`: "cpp" steps MuJoCo, the sensors and the controller in C++ between events (the
        commands, pushes and stand-up stay in Python), "python" in this module's loop (the
        reference; the two give the same log bit for bit), "auto" the C++ loop where this build
        has it and no `viewer` asks for every tick."""
        check_number(duration, "duration", 0.0, strict=True, unit="s")
        check_number(walk_start, "walk_start", 0.0, unit="s")
        check_number(stand_up_at, "stand_up_at", 0.0, unit="s")
        if walk_start + duration > MAX_DURATION_S:
            raise InvalidParameterError(f"a run lasts at most {MAX_DURATION_S:g} s, got {walk_start + duration:g}")
        if loop not in ("auto", "cpp", "python"):
            raise InvalidParameterError(f"loop must be 'auto', 'cpp' or 'python', got {loop!r}")
        if loop == "cpp" and viewer is not None:
            raise InvalidParameterError("loop='cpp' runs without a viewer (it sees no single tick); use 'python'")
        if loop == "cpp" and not cpp_loop_available():
            raise InvalidParameterError("this build of Legato has no C++ simulation loop (built without MuJoCo's "
                                        "headers, or another MuJoCo version is loaded); use loop='python'")
        use_cpp = loop == "cpp" or (loop == "auto" and viewer is None and cpp_loop_available())
        if self._ran:
            raise InvalidParameterError("a Simulation runs once (the controller keeps its state); make a new one")
        schedule = schedule or CommandSchedule.constant("trot")
        schedule.validate(self.ctrl)
        for d in disturbances or []:
            if not isinstance(d, Disturbance):
                raise InvalidParameterError(f"disturbances must be Disturbance objects, got {d!r}")
        self._ran = True
        schedule.reset()
        plant, ctrl, dt = self.plant, self.ctrl, self.dt
        n_ticks = int(round((walk_start + duration) / dt))
        fields = list(ctrl.log_fields())
        rec = RunRecorder(n_ticks, fields, list(self.robot_model.joint_names), list(self.profile.feet),
                          COMMAND_KEYS, plant.sensors.values.size, self.model.nq, self.model.nv) if log else None
        if rec is not None:
            a = rec.arrays
            c_log, in_log, qpos_log, qvel_log = a["controller"], a["inputs"], a["qpos"], a["qvel"]
            feet_log, grf_log, cmd_log = a["feet"], a["contact_forces"], a["command"]
        contacts_log = np.zeros((n_ticks, 2))
        total_col = fields.index("time_total_us")
        ctrl_times = np.zeros(n_ticks)
        walk_tick = int(round(walk_start / dt))
        stand_tick = int(round(stand_up_at / dt))
        report_every = max(1, int(round(1.0 / dt)))
        pushes = DisturbanceSchedule(disturbances, walk_start, dt)
        quat, gyro, q, dq, tau = plant.sensors.views
        accel = plant.sensors.accel
        inputs = plant.sensors.values
        data = plant.data
        update, write_log = ctrl.update, ctrl.write_log
        read_sensors, apply_torques, record_state = plant.read_sensors, plant.apply_torques, plant.record_state
        state = schedule.state
        command_row = np.array([state[c] for c in COMMAND_KEYS])  # the command in force
        failure = None

        def events(k):
            """What happens at tick k before the sensors are read: both loops call this."""
            if k == stand_tick:
                ctrl.stand_up()
            if pushes.next_tick is not None and k >= pushes.next_tick:
                pushes.apply_due(plant, k)
            if k >= walk_tick and schedule.next_time() <= (k - walk_tick) * dt + 1e-12:
                schedule.apply_due(ctrl, (k - walk_tick) * dt)
                command_row[:] = [state[c] for c in COMMAND_KEYS]

        wall0 = time.perf_counter()
        if use_cpp:
            logs = {"ctrl_times": ctrl_times, "contacts": contacts_log, "total_col": total_col}
            if log:
                logs.update(controller=c_log, inputs=in_log, qpos=qpos_log, qvel=qvel_log, feet=feet_log,
                            contact_forces=grf_log)
            n_ticks, failure = self._run_cpp(n_ticks, stand_tick, walk_tick, report_every, pushes, schedule,
                                             command_row, cmd_log if log else None, logs, log, progress, events)
        for k in range(0 if not use_cpp else n_ticks, n_ticks):
            events(k)
            read_sensors()
            apply_torques(update(quat, gyro, accel, q, dq, tau))
            if log:
                write_log(c_log[k])
                in_log[k] = inputs
                record_state(qpos_log[k], qvel_log[k], feet_log[k], grf_log[k])
                cmd_log[k] = command_row
            # The tick's time: from the row just written, or (not logging) from the controller.
            ctrl_times[k] = c_log[k, total_col] if log else ctrl.timings.total_us
            if k % 10 == 0 and data.ncon:
                contacts_log[k] = plant.non_foot_contacts(), plant.trunk_contacts()
            plant.step()
            if data.time < (k + 0.5) * dt:  # MuJoCo reset the state: the run cannot go on
                failure = plant.failure() or "MuJoCo reset the simulation"
                n_ticks = k + 1
                break
            if viewer is not None:
                viewer(self, k)
            if progress is not None and k % report_every == 0:
                progress(k * dt, n_ticks * dt)
        wall = time.perf_counter() - wall0
        t = np.arange(n_ticks) * dt
        ctrl_times = ctrl_times[:n_ticks]
        contacts_log = contacts_log[:n_ticks]
        meta = {
            "robot": self.robot, "stack": self.stack, "dt": dt, "walk_start": walk_start,
            "seed": self.seed, "noise": dataclasses.asdict(self.noise), "start": self.start,
            "duration": duration, "joint_names": list(self.robot_model.joint_names), "feet": list(self.profile.feet),
            "mujoco": mujoco.__version__, "legato": _legato_version(),
            "replaced_meshes": plant.sim.replaced_meshes, "dropped_inertials": plant.sim.dropped_inertials,
            "repaired_inertials": plant.sim.repaired_inertials,
            "terrain": self.terrain.to_dict(),
            "mujoco_warnings": plant.warnings(),
            "plant": dataclasses.asdict(plant.options),
        }
        stats = {"late_touchdowns": ctrl.late_touchdowns, "touchdowns": ctrl.touchdowns, "step_reflexes": ctrl.step_reflexes,
                 "saturated_ticks": ctrl.saturated_ticks, "joint_range": joint_ranges(self.plant.model, self.robot_model.joint_names)}
        failed = {"failed": failure is not None, "failure": failure}
        if not log:
            return RunLog(self.robot, self.stack, dt, walk_start, t, {}, {}, {
                "wall_s": wall, "real_time_factor": n_ticks * dt / wall, **failed}, meta)
        arrays = {k: v[:n_ticks] for k, v in rec.arrays.items()}
        arrays["non_foot_contacts"][:] = contacts_log
        summary = summarize(t, arrays, rec.columns, walk_start, dt, ctrl_times, wall, stats)
        summary.update(failed)
        return RunLog(self.robot, self.stack, dt, walk_start, t, arrays, rec.columns, summary, meta)


def cpp_loop_available() -> bool:
    """Whether this build has the C++ simulation loop and the loaded MuJoCo is the version of its headers."""
    from legato import _core

    return bool(getattr(_core, "_MUJOCO_LOOP_VERSION", 0)) and _core._MUJOCO_LOOP_VERSION == mujoco.mj_version()


def _libmujoco() -> str:
    import glob
    import os

    libs = sorted(glob.glob(os.path.join(os.path.dirname(mujoco.__file__), "libmujoco.so*")))
    if not libs:
        raise InvalidParameterError(f"no libmujoco.so in {os.path.dirname(mujoco.__file__)}")
    return libs[0]


def _schedule_tick(schedule, k: int, walk_tick: int, dt: float, n_ticks: int) -> int:
    """The first tick after k at which the Python loop applies the schedule's next point."""
    t = schedule.next_time()
    if not np.isfinite(t):
        return n_ticks

    def due(j):
        return j >= walk_tick and t <= (j - walk_tick) * dt + 1e-12

    j = max(k + 1, walk_tick + int(np.floor(max(t - 1e-12, 0.0) / dt)) - 1)
    while j > k + 1 and due(j - 1):
        j -= 1
    while j < n_ticks and not due(j):
        j += 1
    return j


def _legato_version() -> str:
    import legato

    return legato.__version__
