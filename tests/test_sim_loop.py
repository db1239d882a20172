"""The C++ simulation loop (legato._core._SimLoop) against the Python loop, the reference: the
same seed, commands, pushes, noise and delay give the same log, bit for bit."""
import numpy as np
import pytest

from legato.locomotion import make_locomotion
from legato.sim.plant import Disturbance, PlantOptions
from legato.sim.runner import CommandPoint, CommandSchedule, Simulation, cpp_loop_available
from legato.sim.sensors import SensorNoise


def test_this_build_has_the_cpp_loop():
    """MuJoCo is a build requirement (its headers), so every build has the C++ loop, and the
    loaded MuJoCo is the version of its headers (`mujoco>=4.0,<5` at run time may differ: then
    this fails, and loop="auto" falls back to the Python loop)."""
    from legato import _core

    assert _core._MUJOCO_LOOP_VERSION > 0, "built without MuJoCo's headers"
    assert cpp_loop_available(), "the loaded MuJoCo is not the version of the headers"


def schedule():
    return CommandSchedule([
        CommandPoint(0.0, gait="trot", vx=0.3),
        CommandPoint(1.0005, vy=0.1, yaw_rate=0.3),  # between two ticks
        CommandPoint(1.8, gait="crawl", vx=0.1, vy=0.0, yaw_rate=0.0),
        CommandPoint(2.7, gait="trot", height=0.5, pitch=0.05),
    ])


def pushes():
    return [Disturbance(t=0.6, velocity=[0.0, 0.3, 0.0]), Disturbance(t=1.3, force=[0.0, 80.0, 0.0], duration=0.1)]


def same_logs(a, b):
    assert a.arrays.keys() == b.arrays.keys()
    for k in a.arrays:
        x, y = a.arrays[k], b.arrays[k]
        if k == "controller":  # its own timers differ from run to run
            keep = [i for i, c in enumerate(a.columns[k]) if not c.startswith("time_")]
            x, y = x[:, keep], y[:, keep]
        assert x.shape == y.shape, k
        assert np.array_equal(x, y, equal_nan=True), (k, np.nanmax(np.abs(x - y)))


@pytest.mark.parametrize("robot,stack,noise,delay,fused", [
    ("hyq", "S1", True, 0.002, False),
    ("anymal_c", "S3", True, 0.0, False),
    ("go1", "S1", False, 0.001, False),
    ("anymal_c", "S1", True, 0.001, True),  # the accelerometer's noise and the fused velocity estimate
])
def test_cpp_loop_gives_the_python_loops_log(robot, stack, noise, delay, fused):
    runs, progress = {}, {}
    for loop in ("python", "cpp"):
        calls = progress[loop] = []
        ctrl = make_locomotion(robot, stack=stack, velocity_accelerometer=True) if fused else None
        sim = Simulation(robot, ctrl, stack=stack, seed=7, noise=SensorNoise.realistic() if noise else None,
                         plant=PlantOptions(actuation_delay=delay, payload_kg=2.0))
        runs[loop] = sim.run(3.5, schedule(), walk_start=2.5, disturbances=pushes(), loop=loop,
                             progress=lambda t, total, _c=calls: _c.append((t, total)))
    a, b = runs["python"], runs["cpp"]
    same_logs(a, b)
    assert progress["python"] == progress["cpp"] and len(progress["cpp"]) == 6
    assert not b.summary["fell"] and b.summary["stood_up"]
    # the walk really happened: the commands, a gait switch and the pushes are in the log
    assert set(np.unique(b.column("controller", "gait_index"))) == {0.0, 1.0}
    for key in ("distance_m", "saturated_ticks", "touchdowns", "late_touchdowns"):
        assert a.summary[key] == b.summary[key], key


def test_cpp_loop_without_log_and_its_checks():
    a = Simulation("hyq", seed=1).run(1.0, CommandSchedule.constant("trot", vx=0.2), walk_start=1.5, log=False,
                                      loop="python")
    b = Simulation("hyq", seed=1).run(1.0, CommandSchedule.constant("trot", vx=0.2), walk_start=1.5, log=False,
                                      loop="cpp")
    assert b.summary["failed"] is False and b.summary["real_time_factor"] > 0
    assert a.summary["failed"] is False
    from legato.errors import InvalidParameterError

    with pytest.raises(InvalidParameterError, match="loop must be"):
        Simulation("hyq").run(1.0, loop="fortran")
    with pytest.raises(InvalidParameterError, match="without a viewer"):
        Simulation("hyq").run(1.0, loop="cpp", viewer=lambda sim, k: None)
