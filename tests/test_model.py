"""RobotModel against Pinocchio's own Python results and finite differences."""
import numpy as np
import pinocchio as pin
import pytest

from conftest import random_state


@pytest.fixture(scope="module")
def pin_model(hyq):
    _, profile = hyq
    pm = pin.buildModelFromUrdf(str(profile.urdf), pin.JointModelFreeFlyer())
    pm.armature[6:] = profile.armature()  # the profile's rotor inertia, on M's diagonal (CRBA)
    return pm


def full_state(quat, omega, q, v):
    return np.r_[0, 0, 0, quat, q], np.r_[0, 0, 0, omega, v]


@pytest.mark.parametrize("seed", range(5))
def test_dynamics_and_kinematics_match_pinocchio(hyq, pin_model, seed):
    model, profile = hyq
    rng = np.random.default_rng(seed)
    quat, omega, q, v = random_state(rng, profile.nominal_posture, scale=2.0)
    model.update(quat, omega, q, v)
    qf, vf = full_state(quat, omega, q, v)
    data = pin_model.createData()
    M = pin.crba(pin_model, data, qf)
    M = np.triu(M) + np.triu(M, 1).T
    np.testing.assert_allclose(model.mass_matrix, M, atol=1e-10)
    np.testing.assert_allclose(model.nonlinear_effects, pin.nonLinearEffects(pin_model, data, qf, vf), atol=1e-9)
    pin.forwardKinematics(pin_model, data, qf, vf, np.zeros(pin_model.nv))
    pin.computeJointJacobians(pin_model, data, qf)
    pin.updateFramePlacements(pin_model, data)
    for i, foot in enumerate(profile.feet):
        fid = pin_model.getFrameId(foot)
        J = pin.getFrameJacobian(pin_model, data, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
        np.testing.assert_allclose(model.foot_jacobian(i), J, atol=1e-10)
        np.testing.assert_allclose(model.foot_position_world(i), data.oMf[fid].translation, atol=1e-12)
        drift = pin.getFrameClassicalAcceleration(pin_model, data, fid, pin.LOCAL_WORLD_ALIGNED).linear
        np.testing.assert_allclose(model.foot_drift(i), drift, atol=1e-9)
        R = data.oMi[1].rotation
        np.testing.assert_allclose(model.foot_position_base(i), R.T @ data.oMf[fid].translation, atol=1e-12)
        Rh = model.rotation_horizontal_to_world
        np.testing.assert_allclose(model.foot_position_horizontal(i), Rh.T @ data.oMf[fid].translation, atol=1e-12)
    # Horizontal frame: yaw only, and the base's x axis projects onto H's x-z plane.
    Rh = model.rotation_horizontal_to_world
    assert abs(Rh[2, 2] - 1.0) < 1e-12
    x_base_in_h = Rh.T @ model.rotation_base_to_world[:, 0]
    assert abs(x_base_in_h[1]) < 1e-12


@pytest.mark.parametrize("seed", range(3))
def test_foot_jacobian_matches_finite_differences(hyq, seed):
    model, profile = hyq
    rng = np.random.default_rng(100 + seed)
    quat, omega, q, v = random_state(rng, profile.nominal_posture)
    model.update(quat, omega, q, v)
    J = np.vstack([model.foot_jacobian(i) for i in range(4)])
    p0 = np.concatenate([model.foot_position_world(i) for i in range(4)])
    eps = 1e-6
    R0 = model.rotation_base_to_world
    Jfd = np.zeros_like(J)
    for k in range(18):
        dv = np.zeros(18)
        dv[k] = eps
        # Integrate on the manifold: base rotation R0 exp(dw), joints q + dq, base position R0 dv_lin.
        if k < 3:
            p = p0 + np.tile(R0 @ dv[:3], 4)
        else:
            Rn = R0 @ pin.exp3(dv[3:6])
            quat_n = pin.Quaternion(Rn).coeffs()
            model.update(quat_n, omega, q + dv[6:], v)
            p = np.concatenate([model.foot_position_world(i) for i in range(4)])
        Jfd[:, k] = (p - p0) / eps
    model.update(quat, omega, q, v)
    np.testing.assert_allclose(J, Jfd, atol=1e-5)


def test_base_orientation_jacobian_gives_world_angular_velocity(hyq):
    model, profile = hyq
    rng = np.random.default_rng(5)
    quat, omega, q, v = random_state(rng, profile.nominal_posture)
    model.update(quat, omega, q, v)
    np.testing.assert_allclose(model.base_orientation_jacobian @ model.v, model.rotation_base_to_world @ omega, atol=1e-12)
    np.testing.assert_allclose(model.base_angular_velocity_world, model.rotation_base_to_world @ omega, atol=1e-12)
