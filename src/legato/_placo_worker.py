"""A script, not part of the API: legato.bench_placo runs it inside PlaCo's own virtual
environment (PlaCo pins another Pinocchio). PlaCo's DynamicsSolver on the states Legato's
benchmark wrote, a chunk of them per line read from stdin; one JSON line per chunk."""
import importlib.metadata
import json
import os
import re
import sys
import tempfile
import time

import numpy as np
import placo


def main() -> None:
    spec = json.loads(open(sys.argv[1]).read())
    data = np.load(spec["states"])
    # Without the visual meshes (package:// paths PlaCo does not resolve; the dynamics do not read them).
    urdf = re.sub(r"<visual>.*?</visual>", "", open(spec["urdf"]).read(), flags=re.S)
    urdf = re.sub(r"<collision>.*?</collision>", "", urdf, flags=re.S)
    path = os.path.join(tempfile.mkdtemp(), "robot.urdf")
    open(path, "w").write(urdf)
    robot = placo.RobotWrapper(path, placo.Flags.ignore_collisions)
    solver = placo.DynamicsSolver(robot)
    solver.dt = 0.001
    contacts = []
    for foot in spec["feet"]:  # four hard point contacts, switched on for the stance feet
        task = solver.add_position_task(foot, np.zeros(3))
        task.configure(foot, "hard", 1.0)
        c = solver.add_point_contact(task)
        c.mu = spec["friction"]
        contacts.append((task, c))
    trunk = solver.add_orientation_task(spec["base"], np.eye(3))
    trunk.configure("trunk", "soft", 1.0)
    trunk.kp, trunk.kd = spec["orientation_kp"], spec["orientation_kd"]
    posture = solver.add_joints_task()
    posture.set_joints(dict(zip(spec["joints"], spec["nominal"], strict=True)))
    posture.configure("posture", "soft", 1e-3)
    if spec.get("torque_limits"):
        solver.enable_torque_limits(True)

    def run_chunk(first: int, end: int) -> dict:
        times, ok = [], 0
        for i in range(first, end):
            x, y, z, w = data["quat"][i]
            R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                          [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                          [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
            T = np.eye(4)
            T[:3, :3] = R
            T[2, 3] = spec["height"]
            robot.set_T_world_fbase(T)
            for j, name in enumerate(spec["joints"]):
                robot.set_joint(name, float(data["q"][i][j]))
                robot.set_joint_velocity(name, float(data["v"][i][j]))
            robot.state.qd[3:6] = data["omega"][i]
            for f, (_, c) in enumerate(contacts):
                c.active = bool(data["stance"][i][f])
            # Timed like Legato's tick: the model update (kinematics, dynamics terms) and the solve.
            t0 = time.perf_counter()
            robot.update_kinematics()
            for f, (task, _) in enumerate(contacts):
                task.target_world = robot.get_T_world_frame(spec["feet"][f])[:3, 3]
            res = solver.solve(False)
            times.append((time.perf_counter() - t0) * 1e6)
            ok += bool(res.success)
        return {"times_us": times, "solved": ok, "placo": importlib.metadata.version("placo")}

    # One chunk of states per line read ("first end"): the parent alternates PlaCo's chunks with
    # its own, so that both see the same moments of a machine whose speed drifts.
    for line in sys.stdin:
        first, end = map(int, line.split())
        print(json.dumps(run_chunk(first, end)), flush=True)


if __name__ == "__main__":
    main()
