"""The walking pattern generator's pieces against the paper's equations (Sec. 3, Eq. 19-29),
finite differences and Pinocchio."""
import math

import numpy as np
import pinocchio as pin
import pytest

import legato
from legato import Gait, GaitScheduler, errors


# ------------------------------------------------------------------ swing trajectory (Eq. 26-29)
@pytest.mark.parametrize("L,H,f", [(0.15, 0.1, 2.0), (0.3, 0.08, 3.1), (0.0, 0.1, 2.5)])
def test_swing_trajectory_end_points(L, H, f):
    x0, v0 = legato.swing_trajectory(0.0, L, H, f)
    x1, v1 = legato.swing_trajectory(1.0, L, H, f)
    xm, vm = legato.swing_trajectory(0.5, L, H, f)
    np.testing.assert_allclose(x0, [0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(x1, [L, 0, 0], atol=1e-12)
    np.testing.assert_allclose(xm, [L / 2, 0, H], atol=1e-12)  # apex half-way
    # Eq. 29 at the ends: vertical only, +-pi f H; at the apex horizontal only, pi f L / 2.
    np.testing.assert_allclose(v0, [0, 0, math.pi * f * H], atol=1e-12)
    np.testing.assert_allclose(v1, [0, 0, -math.pi * f * H], atol=1e-12)
    np.testing.assert_allclose(vm, [math.pi * f * L / 2, 0, 0], atol=1e-12)


@pytest.mark.parametrize("s", np.linspace(0.02, 1.45, 12))
def test_swing_velocity_is_the_time_derivative(s):
    L, H, f, depth = 0.2, 0.1, 2.5, 0.1
    dt = 1e-6
    xa, _ = legato.swing_trajectory(s - f * dt, L, H, f, depth)
    xb, _ = legato.swing_trajectory(s + f * dt, L, H, f, depth)
    _, v = legato.swing_trajectory(s, L, H, f, depth)
    np.testing.assert_allclose((xb - xa) / (2 * dt), v, atol=1e-5)


def test_swing_reaching_goes_below_then_holds():
    L, H, f = 0.2, 0.1, 2.0
    x, v = legato.swing_trajectory(1.25, L, H, f, reach_depth=0.1)
    assert x[0] == pytest.approx(L) and x[2] < 0.0 and v[2] < 0.0  # still descending past s = 1
    x, v = legato.swing_trajectory(1.8, L, H, f, reach_depth=0.05)
    np.testing.assert_allclose(x, [L, 0, -0.05])
    np.testing.assert_allclose(v, 0.0)
    x, _ = legato.swing_trajectory(1.3, L, H, f, reach_depth=0.0)  # no reaching: stays at 0
    np.testing.assert_allclose(x, [L, 0, 0])


def test_swing_frame_rotation():
    R = legato.swing_frame_rotation(0.7)
    c, s = math.cos(0.7), math.sin(0.7)
    np.testing.assert_allclose(R, [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=1e-12)
    R = legato.swing_frame_rotation(0.3, 0.1, -0.2)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(R, pin.rpy.rpyToMatrix(0.1, -0.2, 0.3), atol=1e-12)


# ------------------------------------------------------------------ foothold planner (Eq. 19-25)
def test_foothold_pure_linear_command():
    v, fsw = np.array([0.3, -0.1]), 2.0
    x0 = np.array([0.37, 0.32])
    p = legato.plan_foothold(v, 0.0, fsw, np.array([0.37, 0.2]), x0, x0)
    np.testing.assert_allclose(p.linear, v / fsw)        # Eq. 19
    np.testing.assert_allclose(p.angular, 0.0)           # Eq. 20 with no yaw rate
    np.testing.assert_allclose(p.offset, 0.0)            # Eq. 22: foot at its virtual foothold
    np.testing.assert_allclose(p.delta, v / fsw)         # Eq. 23
    assert p.length == pytest.approx(np.hypot(0.15, 0.05))        # Eq. 24
    assert p.heading == pytest.approx(math.atan2(-0.05, 0.15))    # Eq. 25


def test_foothold_pure_yaw_command():
    hip, fsw, wz = np.array([0.374, -0.207]), 2.5, 0.4
    x0 = np.array([0.37, -0.32])
    foot = x0 + np.array([-0.05, 0.02])   # the foot has drifted from its virtual foothold
    p = legato.plan_foothold(np.zeros(2), wz, fsw, hip, x0, foot)
    expected_angular = np.cross([0, 0, wz], [hip[0], hip[1], 0])[:2] / fsw   # Eq. 20
    np.testing.assert_allclose(p.angular, expected_angular, atol=1e-12)
    np.testing.assert_allclose(p.linear, 0.0)
    np.testing.assert_allclose(p.offset, x0 - foot)      # Eq. 22: back to the virtual foothold
    np.testing.assert_allclose(p.delta, expected_angular + x0 - foot)
    # Turning left moves a right front foot forward and to the left.
    assert expected_angular[0] > 0 and expected_angular[1] > 0


# ------------------------------------------------------------------ gait scheduler (Sec. 3.1)
def _trigger_times(sched, duration, dt=1e-3):
    times = {i: [] for i in range(4)}
    sched.start()
    for k in range(int(round(duration / dt))):
        for i, fired in enumerate(sched.step(dt)):
            if fired:
                times[i].append(round(k * dt, 6))
    return times


def test_trot_sequence_and_duty_factor():
    g = Gait.trot(0.8, 0.65)
    assert g.swing_time == pytest.approx(0.8 * 0.35) and g.swing_frequency == pytest.approx(1 / 0.28)
    times = _trigger_times(GaitScheduler(4, g), 1.7)
    # LF and RH together at 0, T, 2T; RF and LH half a cycle later.
    assert times[0] == times[3] == [0.0, 0.8, 1.6]
    assert times[1] == times[2] == [0.4, 1.2]


def test_crawl_sequence_one_leg_at_a_time():
    g = Gait.crawl(1.6, 0.8)
    times = _trigger_times(GaitScheduler(4, g), 1.6 - 1e-3)
    order = sorted((t[0], leg) for leg, t in times.items())
    assert [leg for _, leg in order] == [2, 0, 3, 1]   # LH, LF, RH, RF (Fig. 4)
    assert [t for t, _ in order] == pytest.approx([0.0, 0.4, 0.8, 1.2], abs=1.1e-3)
    assert g.swing_time < 0.25 * g.cycle_time         # never two legs in the air


def test_gait_switch_waits_for_the_cycle_boundary():
    sched = GaitScheduler(4, Gait.crawl(1.0, 0.8))
    sched.start()
    sched.step(1e-3)
    for _ in range(300):
        sched.step(1e-3)
    sched.set_gait(Gait.trot(0.8, 0.65))
    assert sched.gait_change_pending and sched.gait.name == "crawl"
    fired = []
    while sched.gait.name == "crawl":
        fired.append(sched.step(1e-3).copy())
    assert not sched.gait_change_pending
    assert sched.phase < 0.01            # it changed at the wrap
    assert list(fired[-1]) == [1, 0, 0, 1]  # the trot's first pair starts the new cycle


def test_gait_validation_errors():
    with pytest.raises(errors.InvalidParameterError, match="duty_factor must be in \\(0, 1\\), got 1.2"):
        Gait("bad", 1.0, 1.2, [0, 0.5, 0.5, 0]).validate(4)
    with pytest.raises(errors.DimensionError, match="one entry per leg \\(4\\), got 3"):
        Gait("bad", 1.0, 0.6, [0, 0.5, 0.5]).validate(4)
    with pytest.raises(errors.InvalidParameterError, match="liftoff_phase\\[1\\] must be in \\[0, 1\\)"):
        Gait("bad", 1.0, 0.6, [0, 1.5, 0.5, 0]).validate(4)
    with pytest.raises(errors.InvalidParameterError, match="cycle_time"):
        GaitScheduler(4, Gait("bad", -1.0, 0.6, [0, 0.5, 0.5, 0]))


# ------------------------------------------------------------------ kinematics used by CLIK
@pytest.mark.parametrize("robot", ["hyq", "anymal_c"])
def test_reference_kinematics_against_pinocchio(robot):
    model, profile = legato.load_robot(robot)
    pmodel = pin.buildModelFromUrdf(str(profile.urdf), pin.JointModelFreeFlyer())
    pdata = pmodel.createData()
    rng = np.random.default_rng(3)
    q = profile.nominal_posture + rng.uniform(-0.3, 0.3, model.n_joints)
    feet, J = model.reference_kinematics(q)
    qfull = np.concatenate([[0, 0, 0, 0, 0, 0, 1], q])
    pin.framesForwardKinematics(pmodel, pdata, qfull)
    for i, name in enumerate(profile.feet):
        np.testing.assert_allclose(feet[:, i], pdata.oMf[pmodel.getFrameId(name)].translation, atol=1e-12)
        # Leg Jacobian by central differences.
        leg = model.leg_joints(i)
        for k, j in enumerate(leg):
            dq = np.zeros_like(q)
            dq[j] = 1e-6
            fp, _ = model.reference_kinematics(q + dq)
            fm, _ = model.reference_kinematics(q - dq)
            np.testing.assert_allclose((fp[:, i] - fm[:, i]) / 2e-6, J[3 * i:3 * i + 3, k], atol=1e-6)
    # The legs' joints are the foot's supporting joints, three each, disjoint.
    legs = [model.leg_joints(i) for i in range(4)]
    assert sorted(sum(legs, [])) == list(range(12))


def test_com_base_against_pinocchio():
    model, profile = legato.load_robot("hyq")
    pmodel = pin.buildModelFromUrdf(str(profile.urdf), pin.JointModelFreeFlyer())
    qfull = np.concatenate([[0, 0, 0, 0, 0, 0, 1], profile.nominal_posture])
    np.testing.assert_allclose(model.com_base(profile.nominal_posture),
                               pin.centerOfMass(pmodel, pmodel.createData(), qfull), atol=1e-12)


# ------------------------------------------------------------------ estimators (Eq. 16-18)
def test_contact_force_estimate_inverts_the_leg_equation():
    """tau = h - J^T F for a static leg: Eq. 18 gives F back; with qdd, tau = M qdd + h - J^T F."""
    model, profile = legato.load_robot("hyq")
    rng = np.random.default_rng(5)
    quat = np.array([0.05, -0.03, 0.1, 1.0])
    quat /= np.linalg.norm(quat)
    q = profile.nominal_posture + rng.uniform(-0.2, 0.2, 12)
    model.update(quat, rng.normal(0, 0.3, 3), q, rng.normal(0, 0.5, 12))
    F = rng.normal(0, 100, 12) + np.tile([0, 0, 200.0], 4)
    qdd = rng.normal(0, 5, 18)
    tau_static = (model.nonlinear_effects - model.feet_jacobian.T @ F)[6:]
    tau_dyn = (model.mass_matrix @ qdd + model.nonlinear_effects - model.feet_jacobian.T @ F)[6:]
    for i in range(4):
        np.testing.assert_allclose(legato.estimate_contact_force(model, i, tau_static), F[3 * i:3 * i + 3], atol=1e-8)
        np.testing.assert_allclose(legato.estimate_contact_force(model, i, tau_dyn, qdd), F[3 * i:3 * i + 3], atol=1e-8)


def test_base_height_estimate():
    model, profile = legato.load_robot("hyq")
    quat = np.array([0.1, 0.05, 0.3, 1.0])
    quat /= np.linalg.norm(quat)
    model.update(quat, np.zeros(3), profile.nominal_posture, np.zeros(12))
    z = np.array([model.foot_position_world(i)[2] for i in range(4)])
    assert legato.estimate_base_height(model, [True] * 4) == pytest.approx(-z.mean())
    assert legato.estimate_base_height(model, [True, False, False, True]) == pytest.approx(-(z[0] + z[3]) / 2)
    assert math.isnan(legato.estimate_base_height(model, [False] * 4))
