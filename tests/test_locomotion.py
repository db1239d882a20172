"""Closed loop in MuJoCo (issue 3): HyQ and ANYmal C stand, trot, crawl, side-step, turn and
switch gait on command, with only IMU, encoders and applied torques fed to the controller.
Every figure is MuJoCo's ground truth, never the controller's estimate."""
import functools

import numpy as np
import pytest

import legato
from legato import errors
from legato.sim.runner import CommandPoint, CommandSchedule, RunLog, Simulation, load_commands, quat_wxyz_to_rpy

ROBOTS = ["hyq", "anymal_c"]
WALK_START = 3.0


@functools.cache
def run(robot, stack="S1", gait="trot", vx=0.0, vy=0.0, yaw_rate=0.0, duration=20.0, switch_at=None,
        noise=False, seed=0):
    sim = Simulation(robot, stack=stack, seed=seed,
                     noise=legato.sim.runner.SensorNoise.realistic() if noise else None)
    points = [CommandPoint(t=0.0, vx=vx, vy=vy, yaw_rate=yaw_rate, gait=gait, walk=gait is not None)]
    if switch_at is not None:
        points.append(CommandPoint(t=switch_at, gait="trot"))
    return sim.run(duration, CommandSchedule(points), walk_start=WALK_START)


def walking(log, skip=1.0):
    return log.t >= WALK_START + skip


def rpy(log):
    return quat_wxyz_to_rpy(log.arrays["qpos"][:, 3:7])


def assert_upright(log, limit=0.1):
    r = rpy(log)[walking(log, 0.0)]
    assert np.abs(r[:, 0]).max() < limit, f"|roll| reached {np.abs(r[:, 0]).max():.3f} rad"
    assert np.abs(r[:, 1]).max() < limit, f"|pitch| reached {np.abs(r[:, 1]).max():.3f} rad"
    assert log.summary["non_foot_contact_ticks"] == 0, "a part other than the feet touched the ground"
    assert not log.summary["fell"]
    assert log.summary["wbc_failed_ticks"] == 0


@pytest.mark.parametrize("robot", ROBOTS)
def test_stands_up_and_stands_still(robot):
    log = run(robot, gait=None, duration=5.0)
    q = log.arrays["qpos"]
    mode = log.column("controller", "mode")
    assert mode[0] == int(legato.LocomotionMode.IDLE.value)
    assert (mode[walking(log, 0.0)] == int(legato.LocomotionMode.STANDING.value)).all()
    z0 = q[0, 2]
    profile = legato.load_profile(robot)
    # It stood up from lying: the base rose by more than 15 cm to the commanded height.
    assert q[-1, 2] - z0 > 0.15
    i0 = np.argmax(walking(log, 0.0))
    drift = np.linalg.norm(q[-1, :3] - q[i0, :3])
    assert drift < 0.05, f"base drifted {drift:.3f} m in 5 s"
    assert_upright(log, 0.05)
    assert abs(log.summary["height_error_m"]["mean"]) < 0.01
    assert profile.name == robot


@pytest.mark.parametrize("robot", ROBOTS)
def test_trot_forward(robot):
    log = run(robot, vx=0.3)
    v = log.summary["mean_velocity"]
    assert v["vx"] == pytest.approx(0.3, rel=0.2)
    assert abs(v["vy"]) < 0.06 and abs(v["yaw_rate"]) < 0.05
    assert_upright(log)
    assert log.summary["late_touchdowns"] == 0
    # Each leg stands for about the duty factor of the cycle (haptic touch-down ends the swing).
    gait = legato.make_locomotion(robot).gait
    phases = log.arrays["controller"][walking(log), :][:, [log.columns["controller"].index(f"leg_phase_{i}") for i in range(4)]]
    stance_fraction = 1.0 - phases.mean(axis=0)
    np.testing.assert_allclose(stance_fraction, gait.duty_factor, atol=0.06)
    # Diagonal pairs swing together.
    assert (phases[:, 0] == phases[:, 3]).mean() > 0.95 and (phases[:, 1] == phases[:, 2]).mean() > 0.95


@pytest.mark.parametrize("robot", ROBOTS)
def test_crawl_forward(robot):
    log = run(robot, gait="crawl", vx=0.1)
    assert log.summary["mean_velocity"]["vx"] == pytest.approx(0.1, rel=0.3)
    assert_upright(log)
    phases = log.arrays["controller"][walking(log), :][:, [log.columns["controller"].index(f"leg_phase_{i}") for i in range(4)]]
    assert phases.sum(axis=1).max() == 1, "a crawl swings one leg at a time"
    assert log.summary["distance_m"] > 1.4


@pytest.mark.parametrize("robot", ROBOTS)
def test_lateral_command(robot):
    log = run(robot, vy=0.2, duration=10.0)
    v = log.summary["mean_velocity"]
    assert v["vy"] == pytest.approx(0.2, rel=0.3)
    assert abs(v["vx"]) < 0.05
    assert_upright(log)


@pytest.mark.parametrize("robot", ROBOTS)
def test_turning_command(robot):
    log = run(robot, yaw_rate=0.3, duration=10.0)
    v = log.summary["mean_velocity"]
    assert v["yaw_rate"] == pytest.approx(0.3, rel=0.3)
    assert np.hypot(v["vx"], v["vy"]) < 0.05  # turns on the spot
    assert_upright(log)


@pytest.mark.parametrize("robot", ROBOTS)
def test_crawl_to_trot_switch_while_walking(robot):
    log = run(robot, gait="crawl", vx=0.1, duration=16.0, switch_at=8.0)
    gait_index = log.column("controller", "gait_index")
    names = [g.name for g in legato.make_locomotion(robot).gaits]
    after = walking(log, 0.0)
    seq = gait_index[after]
    assert names[int(seq[0])] == "crawl" and names[int(seq[-1])] == "trot"
    switched_at = log.t[after][np.argmax(seq != seq[0])] - WALK_START
    assert 8.0 <= switched_at < 8.0 + 1.7  # at the crawl's next cycle boundary
    phases = log.arrays["controller"][:, [log.columns["controller"].index(f"leg_phase_{i}") for i in range(4)]]
    late = log.t >= WALK_START + switched_at + 1.0
    assert phases[late].sum(axis=1).max() == 2  # trotting: two legs in the air
    assert_upright(log)
    # It kept walking through the switch.
    x = log.arrays["qpos"][:, 0]
    assert x[-1] - x[np.argmax(log.t >= WALK_START + switched_at)] > 0.5


@pytest.mark.parametrize("robot", ROBOTS)
def test_s3_trots_too(robot):
    log = run(robot, stack="S3", vx=0.3, duration=10.0)
    assert log.summary["mean_velocity"]["vx"] == pytest.approx(0.3, rel=0.2)
    assert_upright(log)


def test_contact_estimator_against_mujoco_on_a_static_stance():
    """Eq. 18 from the applied torques equals MuJoCo's contact forces while standing."""
    log = run("hyq", gait=None, duration=5.0)
    cols = log.columns["controller"]
    est = log.arrays["controller"][:, [cols.index(f"force_estimate_{i}_{c}") for i in range(4) for c in "xyz"]]
    gt = log.arrays["contact_forces"]
    still = walking(log, 1.0)
    weight = legato.load_robot("hyq")[0].total_mass * 9.81
    err = np.abs(est[still] - gt[still]).max()
    assert err < 0.02 * weight, f"estimate differs from MuJoCo by up to {err:.1f} N"
    assert gt[still][:, 2::3].sum(axis=1).mean() == pytest.approx(weight, rel=0.01)
    # Eq. 17: the estimated height equals the base height above the feet (ground truth).
    feet_z = log.arrays["feet"][:, 2::3]
    truth = log.arrays["qpos"][:, 2] - feet_z.mean(axis=1)
    np.testing.assert_allclose(log.column("controller", "height_estimate")[still], truth[still], atol=2e-3)


def test_touchdowns_are_haptic_during_a_trot():
    """Each swing ends on a detected contact: at touch-down the foot is on the ground and MuJoCo
    sees a contact force, never in the air."""
    log = run("hyq", vx=0.3)
    cols = log.columns["controller"]
    for i in range(4):
        phase = log.arrays["controller"][:, cols.index(f"leg_phase_{i}")]
        td = np.nonzero((phase[:-1] == 1) & (phase[1:] == 0))[0] + 1
        assert len(td) > 20
        fz = log.arrays["contact_forces"][td, 3 * i + 2]
        assert (fz > 20.0).all(), f"leg {i}: touch-down without ground contact"


@pytest.mark.parametrize("robot", ROBOTS)
def test_dropped_robot_stands_up_and_walks(robot):
    """Start-up from a drop (15 cm above the ground, nominal posture) as well as from lying."""
    sim = Simulation(robot, start="drop")
    z0 = sim.data.qpos[2]
    log = sim.run(3.0, CommandSchedule([CommandPoint(t=0.0, vx=0.2, gait="trot", walk=True)]))
    assert log.arrays["qpos"][:, 2].min() < z0 - 0.1  # it fell onto its feet first
    assert_upright(log)
    assert log.arrays["qpos"][-1, 0] > 0.3


def test_command_beyond_reach_is_scaled_not_fallen_for():
    """A crawl at 0.6 m/s asks a stance foot to travel 0.58 m: the twist in use is scaled to
    max_stride (ANYmal's crawl without its max_speed, the reach alone)."""
    import dataclasses

    from legato.robots import load_profile

    profile = load_profile("anymal_c")
    gaits = {k: dict(v) for k, v in profile.gaits.items()}
    gaits["crawl"].pop("max_speed")
    profile = dataclasses.replace(profile, gaits=gaits)
    sim = Simulation(profile, stack="S1")
    log = sim.run(8.0, CommandSchedule([CommandPoint(t=0.0, gait="crawl", walk=True, vx=0.6)]))
    assert_upright(log)
    crawl = next(g for g in sim.ctrl.gaits if g.name == "crawl")
    v_max = sim.ctrl.parameters.max_stride / crawl.stance_time
    assert sim.ctrl.twist[0] == pytest.approx(v_max, rel=1e-9)
    assert 0.8 * v_max < log.summary["mean_velocity"]["vx"] < 1.15 * v_max


def test_stand_down():
    sim = Simulation("hyq")
    log = sim.run(4.0, CommandSchedule([CommandPoint(t=0.0, stand_down=True)]), walk_start=3.0)
    mode = log.column("controller", "mode")
    assert mode[-1] == int(legato.LocomotionMode.DOWN.value)
    z = log.arrays["qpos"][:, 2]
    assert z[-1] < z[int(2.9 / log.dt)] - 0.15
    assert log.summary["non_foot_contact_ticks"] == 0 or z[-1] < 0.45


def test_runs_are_deterministic_for_a_seed_with_noise():
    a = run("hyq", vx=0.3, duration=3.0, noise=True, seed=7)
    b = Simulation("hyq", seed=7, noise=legato.sim.runner.SensorNoise.realistic()).run(
        3.0, CommandSchedule([CommandPoint(t=0.0, vx=0.3, gait="trot", walk=True)]), walk_start=WALK_START)
    c = run("hyq", vx=0.3, duration=3.0, noise=True, seed=8)
    np.testing.assert_array_equal(a.arrays["qpos"], b.arrays["qpos"])
    assert not np.array_equal(a.arrays["qpos"], c.arrays["qpos"])


def test_trots_with_realistic_sensor_noise():
    log = run("hyq", vx=0.3, duration=10.0, noise=True, seed=1)
    assert log.summary["mean_velocity"]["vx"] == pytest.approx(0.3, rel=0.2)
    assert_upright(log)


def test_log_round_trip_and_csv(tmp_path):
    log = run("hyq", gait=None, duration=5.0)
    path = log.save(tmp_path / "run.npz")
    back = RunLog.load(path)
    assert back.columns == log.columns and back.summary == log.summary
    np.testing.assert_allclose(back.arrays["qpos"], log.arrays["qpos"], rtol=1e-6, atol=1e-6)
    folder = log.save(tmp_path / "csv")
    data = np.loadtxt(folder / "qpos.csv", delimiter=",", skiprows=1)
    header = (folder / "qpos.csv").read_text().splitlines()[0].split(",")
    assert header[:4] == ["t", "base_x", "base_y", "base_z"]
    np.testing.assert_allclose(data[:, 3], log.arrays["qpos"][:, 2])


def test_command_file(tmp_path):
    f = tmp_path / "cmd.toml"
    f.write_text('[[command]]\nt = 0.0\ngait = "trot"\nwalk = true\nvx = 0.2\n\n'
                 '[[command]]\nt = 1.0\nyaw_rate = 0.2\n')
    sched = load_commands(f)
    assert [p.t for p in sched.points] == [0.0, 1.0]
    bad = tmp_path / "bad.toml"
    bad.write_text('[[command]]\nt = 0.0\nspeed = 1.0\n')
    with pytest.raises(errors.UnknownNameError, match="unknown keys \\['speed'\\]"):
        load_commands(bad)


def test_controller_input_errors():
    loco = legato.make_locomotion("hyq")
    q = loco.profile.nominal_posture
    quat = np.array([0.0, 0.0, 0.0, 1.0])
    with pytest.raises(errors.DimensionError, match="tau_measured must have 12 entries, got 11"):
        loco.update(quat, np.zeros(3), q, np.zeros(12), np.zeros(11))
    # A bad value is no error of the tick's: the reading is replaced by the last good one.
    tau = loco.update(np.array([0.0, np.nan, 0.0, 1.0]), np.zeros(3), q, np.zeros(12), np.zeros(12))
    assert np.all(np.isfinite(tau)) and loco.sensors_replaced == 1
    with pytest.raises(errors.NonFiniteError, match="twist"):
        loco.set_command(legato.command(vx=float("nan")))
    with pytest.raises(errors.InvalidParameterError, match="roll and pitch must be within"):
        loco.set_command(legato.command(roll=1.0))
    with pytest.raises(errors.UnknownNameError, match="unknown gait 'gallop'; gaits are: trot, crawl"):
        loco.set_gait("gallop")
    with pytest.raises(errors.InvalidParameterError, match="duty_factor"):
        loco.set_gait_timing(0.8, 1.5)
    with pytest.raises(errors.UnknownNameError, match="unknown locomotion parameter 'stepheight'"):
        legato.make_locomotion("hyq", stepheight=0.1)
    # Idle: zero torques, never NaN.
    tau = loco.update(quat, np.zeros(3), q, np.zeros(12), np.zeros(12))
    assert np.array_equal(tau, np.zeros(12))
