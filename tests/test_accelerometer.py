"""The IMU's accelerometer: MuJoCo's reading against finite differences of the true base velocity,
its noise from a generator of its own, and the base velocity estimate that fuses it with the
leg odometry (LocomotionParameters.velocity_accelerometer)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from legato.errors import InvalidParameterError
from legato.locomotion import make_locomotion
from legato.sim.runner import CommandPoint, CommandSchedule, SensorNoise, Simulation

G = 9.81


def rotations(log) -> np.ndarray:
    """Base-to-world rotations from the logged ground-truth quaternions (w, x, y, z)."""
    w, x, y, z = (log.column("qpos", f"base_q{c}") for c in "wxyz")
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], 1)


def columns(log, array, names):
    return np.stack([log.column(array, n) for n in names], 1)


def test_the_reading_is_the_base_acceleration_minus_gravity_in_the_base_frame():
    """R a - g equals the finite difference of MuJoCo's base velocity over the step before the
    reading (the sensor sees the last step's acceleration), while trotting; it reads 0 in the
    free fall from the start pose, +g up when standing."""
    log = Simulation("hyq", seed=2).run(1.0, CommandSchedule.constant("trot", vx=0.3), walk_start=3.0)
    a = columns(log, "inputs", ["accel_x", "accel_y", "accel_z"])
    a_world = np.einsum("kij,kj->ki", rotations(log), a)
    v = columns(log, "qvel", ["base_vx", "base_vy", "base_vz"])
    fd = np.diff(v, axis=0) / log.dt  # fd[k]: over step k; read at tick k + 1
    walk = slice(int(round(3.2 / log.dt)), len(v) - 1)
    err = a_world[walk.start + 1:walk.stop + 1] - np.array([0.0, 0.0, G]) - fd[walk]
    signal = np.sqrt((fd[walk] ** 2).mean(0))
    assert (signal > 0.5).all(), signal  # the trot shakes the trunk on every axis
    assert np.sqrt((err ** 2).mean(0)).max() < 0.01 * signal.min()
    assert np.abs(a[5:40]).max() < 0.5  # falling from the start pose onto the ground
    standing = (log.t > 2.9) & (log.t < 2.99)  # the stand-up (0.2 to 2.2 s) has settled
    assert np.allclose(a_world[standing], [0.0, 0.0, G], atol=0.1)


def test_its_noise_leaves_every_other_reading_as_it_was():
    """The accelerometer draws from a generator of its own: with or without its noise, the other
    inputs (and so, with the fusion off, the whole run) are the same to the bit."""
    base = SensorNoise.realistic()
    assert base.accel_std > 0 and base.accel_bias_std > 0
    quiet = dataclasses.replace(base, accel_std=0.0, accel_bias_std=0.0)
    logs = [Simulation("anymal_c", seed=5, noise=n).run(0.5, CommandSchedule.constant("trot", vx=0.2), walk_start=1.0)
            for n in (base, quiet)]
    a, b = (log.arrays["inputs"] for log in logs)
    cols = logs[0].columns["inputs"]
    accel = [cols.index(f"accel_{c}") for c in "xyz"]
    others = [i for i in range(len(cols)) if i not in accel]
    assert np.array_equal(a[:, others], b[:, others])
    assert np.array_equal(logs[0].arrays["qpos"], logs[1].arrays["qpos"])
    noise = a[:, accel] - b[:, accel]
    assert 0.01 < noise[:, 2].std() < 0.03  # 0.02 m/s^2 per sample
    bias = noise.mean(0)
    assert np.allclose(bias, noise[:200].mean(0), atol=0.01)  # a constant bias, once per run


def velocity_errors(robot, fused, seed=4):
    ctrl = make_locomotion(robot, velocity_accelerometer=fused)
    log = Simulation(robot, ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model)).run(
        3.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.4, yaw_rate=0.2)]))
    est = columns(log, "controller", [f"velocity_estimate_{c}" for c in "xyz"])
    true = columns(log, "qvel", ["base_vx", "base_vy", "base_vz"])
    w = log.t > log.walk_start + 1.0
    assert not log.summary["fell"]
    return np.sqrt(((est - true)[w] ** 2).mean(0)), ctrl


@pytest.mark.parametrize("robot", ["hyq", "anymal_c"])
def test_the_fused_estimate_is_closer_to_the_true_velocity(robot):
    """A trot with realistic noise: the odometry's error (feet that roll and bounce, encoder
    noise differentiated) against the complementary filter's, per axis."""
    odometry, _ = velocity_errors(robot, fused=False)
    fused, ctrl = velocity_errors(robot, fused=True)
    assert ctrl.accelerometer_rejected == 0
    assert np.linalg.norm(fused) < 0.8 * np.linalg.norm(odometry), (fused, odometry)
    assert fused[2] < 0.5 * odometry[2]  # the vertical axis most: the feet's bounce


def tick_inputs(ctrl):
    q = np.array(ctrl.profile.nominal_posture)
    return np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3), q, np.zeros(ctrl.model.n_joints), np.zeros(ctrl.model.n_joints)


def test_a_bad_reading_is_not_used_and_the_update_without_it_stays():
    ctrl = make_locomotion("hyq", velocity_accelerometer=True)
    quat, gyro, q, dq, tau = tick_inputs(ctrl)
    ctrl.update(quat, gyro, np.array([0.0, 0.0, G]), q, dq, tau)
    for bad in ([np.nan, 0.0, G], [0.0, 0.0, 1e4], [np.inf, 0.0, 0.0]):
        out = ctrl.update(quat, gyro, np.array(bad), q, dq, tau)
        assert np.isfinite(out).all()
    assert ctrl.accelerometer_rejected == 3
    assert np.isfinite(ctrl.update(quat, gyro, q, dq, tau)).all()  # no reading: odometry alone
    assert ctrl.accelerometer_rejected == 3
    assert np.isfinite(ctrl.estimated_velocity).all()


def test_the_fusion_time_must_be_positive():
    for bad in (0.0, -0.1, np.nan):
        with pytest.raises(InvalidParameterError, match="velocity_fusion_time"):
            make_locomotion("hyq", velocity_fusion_time=bad)


def test_the_estimate_is_a_complementary_filter():
    """Standing still on the model's feet (the odometry reads 0) under a constant 1 m/s^2 forward
    reading: each tick predicts v + dt a, then corrects toward the odometry by dt / tau, so v
    rises toward a (tau - dt); the same recursion computed here, and the vertical axis stays 0."""
    tau_f = 0.05
    ctrl = make_locomotion("hyq", velocity_accelerometer=True, velocity_fusion_time=tau_f)
    quat, gyro, q, dq, tau = tick_inputs(ctrl)
    dt = ctrl.parameters.dt
    v = 0.0
    for _ in range(300):
        ctrl.update(quat, gyro, np.array([1.0, 0.0, G]), q, dq, tau)
        v += dt * 1.0
        v += (dt / tau_f) * (0.0 - v)
    est = np.array(ctrl.estimated_velocity)
    assert est[0] == pytest.approx(v, rel=1e-9)
    assert v == pytest.approx(1.0 * (tau_f - dt), rel=0.01)  # the discrete filter's steady state, a (tau - dt)
    assert abs(est[1]) < 1e-12 and abs(est[2]) < 1e-12
