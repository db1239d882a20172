"""Whole-body controller: standing, strict and weighted priorities, an independent QP solver."""
import numpy as np
import pinocchio as pin
import pytest
import qpsolvers

import legato
from conftest import random_state
from legato import LinearTask, QpStatus, TickStatus

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])
#: Every level solved; CLIPPED: and torques beyond the effort limits were clipped (random states).
SOLVED = (TickStatus.OK, TickStatus.CLIPPED)


def stand(ctrl, ticks=3):
    p = ctrl.profile.nominal_posture
    for _ in range(ticks):
        status = ctrl.wbc.update(IDENTITY, np.zeros(3), p, np.zeros(p.size))
    return status


@pytest.mark.parametrize("stack", ["S1", "S3"])
def test_hyq_standing(stack):
    ctrl = legato.make_controller("hyq", stack=stack)
    assert stand(ctrl) == TickStatus.OK
    wbc, model = ctrl.wbc, ctrl.model
    F = wbc.contact_forces.reshape(4, 3)
    weight = model.total_mass * model.gravity
    assert abs(F[:, 2].sum() - weight) < 1e-3 * weight
    np.testing.assert_allclose(wbc.joint_accelerations, 0.0, atol=1e-2)  # [rad/s^2]
    mu = np.sqrt(0.5) * ctrl.profile.friction
    for f in F:
        assert 20.0 - 1e-6 <= f[2] <= 1000.0 + 1e-6
        assert abs(f[0]) <= mu * f[2] + 1e-6 and abs(f[1]) <= mu * f[2] + 1e-6
    # tau* against Pinocchio's inverse dynamics with those contact forces
    pm = pin.buildModelFromUrdf(str(ctrl.profile.urdf), pin.JointModelFreeFlyer())
    pd = pm.createData()
    q = np.r_[0, 0, 0, IDENTITY, ctrl.profile.nominal_posture]
    pin.forwardKinematics(pm, pd, q)
    pin.updateFramePlacements(pm, pd)
    fext = pin.StdVec_Force()
    for _ in range(pm.njoints):
        fext.append(pin.Force.Zero())
    for i, foot in enumerate(ctrl.profile.feet):
        frame = pm.frames[pm.getFrameId(foot)]
        jid = frame.parentJoint
        # world force at the foot -> spatial force in the parent joint's local frame
        oMj = pd.oMi[jid]
        p_foot = pd.oMf[pm.getFrameId(foot)].translation
        f_local = oMj.rotation.T @ F[i]
        r_local = oMj.rotation.T @ (p_foot - oMj.translation)
        fext[jid] += pin.Force(f_local, np.cross(r_local, f_local))
    tau = pin.rnea(pm, pd, q, np.zeros(18), wbc.joint_accelerations, fext)
    tau[6:] += ctrl.profile.armature() * wbc.joint_accelerations[6:]  # the rotors (RNEA leaves them out)
    np.testing.assert_allclose(wbc.torques, tau[6:], atol=1e-6)
    np.testing.assert_allclose(tau[:6], 0.0, atol=1e-4)  # Eq. 4 holds


def qp_by_daqp(problem):
    """Solve a level's QP with an independent solver (DAQP through qpsolvers). A lower level's
    feasible set can be a degenerate vertex (inequalities active above, held there by Eq. 13,
    and met by the level above only to its tolerance), which DAQP may call infeasible: the
    inequalities are then widened, by 1e-9 up to 1e-7 (the costs compared below are unchanged to
    well within their 1e-6 tolerance)."""
    H, g = np.array(problem.H), np.array(problem.g)
    C, l, u = np.array(problem.C), np.array(problem.l), np.array(problem.u)
    G = np.vstack([C, -C])
    A, b = independent_rows(np.array(problem.A), np.array(problem.b))
    for widen in (0.0, 1e-9, 1e-8, 1e-7):
        h = np.r_[u, -l] + widen
        keep = np.abs(h) < legato.NO_BOUND
        lb = np.array(problem.lb)
        ub = np.array(problem.ub)
        free = lb < ub
        lb[free] -= widen
        ub[free] += widen
        x = qpsolvers.solve_qp(H, g, G[keep], h[keep], A, b, lb, ub, solver="daqp")
        if x is not None:
            return x
    return None


def independent_rows(A, b, tol=1e-9):
    """A row basis of A x = b (a pivoted QR of A^T): the cascade stacks redundant rows (a swing
    foot's zero contact rows, Eq. 13's rows of the levels above), which a dual active-set
    solver such as DAQP may refuse when their right-hand sides agree only to rounding."""
    import scipy.linalg

    if A.shape[0] == 0:
        return A, b
    _, R, piv = scipy.linalg.qr(A.T, mode="economic", pivoting=True)
    d = np.abs(np.diag(R))
    rank = int(np.sum(d > tol * max(1.0, d.max())))
    keep = np.sort(piv[:rank])
    return A[keep], b[keep]


@pytest.mark.parametrize("backend", ["activeset", "proxqp"])
@pytest.mark.parametrize("stack", ["S1", "S3"])
def test_same_qp_by_an_independent_solver(stack, backend):
    ctrl = legato.make_controller("hyq", stack=stack, backend=backend)
    rng = np.random.default_rng(3)
    checked = 0
    for _ in range(20):
        for f in range(4):
            ctrl.contacts.set_stance(f, rng.random() < 0.75)
        quat, omega, q, v = random_state(rng, ctrl.profile.nominal_posture, 0.5)
        if ctrl.wbc.update(quat, omega, q, v) not in SOLVED:
            continue
        for k in range(ctrl.wbc.n_levels):
            P = ctrl.wbc.problem(k)
            x_ref = qp_by_daqp(P)
            assert x_ref is not None
            x = ctrl.wbc.level_solution(k)
            # Compare the optimal costs (unique up to solver tolerance) and the solutions.
            # The optimal value is unique; x itself is only as unique as the regularization
            # (eta = 1e-6) makes it, so the values are compared, and x's feasibility.
            def cost(z, P=P):
                return 0.5 * z @ P.H @ z + P.g @ z

            scale = max(1.0, abs(cost(x_ref)))
            assert abs(cost(x) - cost(x_ref)) <= 1e-6 * scale, (cost(x), cost(x_ref))
            assert np.abs(P.A @ x - P.b).max() < 1e-5
            assert np.all(P.C @ x <= P.u + 1e-5) and np.all(P.C @ x >= P.l - 1e-5)
            assert np.all(x >= P.lb - 1e-5) and np.all(x <= P.ub + 1e-5)
        checked += 1
    assert checked >= 15


def random_hierarchy(rng, ctrl, rows=(6, 6, 6)):
    """Random linear tasks on the HyQ variables under the paper's constraints."""
    layout = legato.VariableLayout.of(ctrl.model)
    tasks = []
    for k, r in enumerate(rows):
        t = LinearTask(layout, r, f"t{k}")
        A = np.zeros((r, layout.nx))
        A[:, :18] = rng.standard_normal((r, 18))
        t.set(A, 5.0 * rng.standard_normal(r))
        tasks.append(t)
    return tasks


def solve_stack(ctrl, levels, constraints):
    stack = levels[0]
    for lvl in levels[1:]:
        stack = stack / lvl
    for c in constraints:
        stack = stack << c
    wbc = legato.WholeBodyController(ctrl.model, ctrl.contacts, stack)
    status = wbc.compute()
    return wbc, status


def test_strict_priority_is_not_degraded_by_lower_levels():
    ctrl = legato.make_controller("hyq", stack="S3")
    stand(ctrl)
    constraints = ctrl.tasks.constraints()
    rng = np.random.default_rng(42)
    improved = 0
    for trial in range(10):
        t = random_hierarchy(rng, ctrl)
        wbc, status = solve_stack(ctrl, t, constraints)
        assert status in SOLVED
        x = wbc.solution
        for k in range(3):
            # level k alone, under the same constraints and the equalities of the levels above
            alone, s = solve_stack(ctrl, t[: k + 1], constraints)
            assert s in SOLVED
            best = alone.level_result(k).cost
            got = float(np.sum((t[k].A @ x - t[k].b) ** 2))
            assert got <= best + 1e-5 * max(1.0, best), (trial, k, got, best)
        # where redundancy remains, the lowest level still improves its own task:
        before = float(np.sum((t[2].A @ wbc.level_solution(1) - t[2].b) ** 2))
        after = float(np.sum((t[2].A @ x - t[2].b) ** 2))
        assert after <= before + 1e-9
        improved += after < 0.5 * before
    assert improved >= 8


def test_s1_close_to_s3_with_weight_ratios_1e3():
    """Sec. 2.3: with ratios of at least 1e3, S1 behaves like S3, "similar but not exactly the
    same". Measured on 30 random states (2 to 4 stance feet): stance-foot accelerations < 5e-3
    m/s^2 in both; the median relative difference of the torques and of the base angular
    acceleration is about 1 % (asserted < 3 %); single states differ by up to ~30 %, where S3's
    strict levels block the posture that S1 trades against the orientation."""
    s3c = legato.make_controller("hyq", stack="S3")
    s1c = legato.make_controller("hyq", stack="S1")
    rng = np.random.default_rng(9)
    d_tau, d_omega = [], []
    for _ in range(30):
        stance = rng.random(4) < 0.8
        if stance.sum() < 2:
            stance[:2] = True
        quat, omega, q, v = random_state(rng, s3c.profile.nominal_posture, 0.1)
        for c in (s3c, s1c):
            for f in range(4):
                c.contacts.set_stance(f, bool(stance[f]))
            c.tasks.orientation.set_reference_rpy(0.05, -0.05, 0.0)
            assert c.wbc.update(quat, omega, q, v) in SOLVED
        J = s3c.model.feet_jacobian
        drift = np.concatenate([s3c.model.foot_drift(i) for i in range(4)])
        for c in (s3c, s1c):
            acc = (J @ c.wbc.joint_accelerations + drift).reshape(4, 3)
            assert np.abs(acc[stance]).max() < 5e-3  # [m/s^2]
        tau3, tau1 = s3c.wbc.generalized_forces[6:], s1c.wbc.generalized_forces[6:]  # before any clipping
        d_tau.append(np.abs(tau3 - tau1).max() / np.abs(tau3).max())
        w3, w1 = (s3c.model.base_orientation_jacobian @ c.wbc.joint_accelerations for c in (s3c, s1c))
        d_omega.append(np.linalg.norm(w3 - w1) / np.linalg.norm(w3))
    assert np.median(d_tau) < 0.03, np.median(d_tau)
    assert np.median(d_omega) < 0.03, np.median(d_omega)


def test_swing_foot_gets_zero_force():
    ctrl = legato.make_controller("hyq", stack="S3")
    ctrl.contacts.set_stance(1, False)
    assert stand(ctrl) == TickStatus.OK
    F = ctrl.wbc.contact_forces.reshape(4, 3)
    np.testing.assert_allclose(F[1], 0.0, atol=1e-6)
    weight = ctrl.model.total_mass * ctrl.model.gravity
    assert F[:, 2].sum() > 0.5 * weight


def pushed_sideways(ctrl):
    """The contact forces (4 x 3) of a weighted QP whose linear task asks 500 N of fx at each foot."""
    layout = legato.VariableLayout.of(ctrl.model)
    push = LinearTask(layout, 4, "push")
    A = np.zeros((4, layout.nx))
    for i in range(4):
        A[i, 18 + 3 * i] = 1.0  # fx of each foot
    push.set(A, np.full(4, 500.0))
    t = ctrl.tasks
    stack = (1e3 * push + t.posture) << t.dynamics << t.friction << t.joint_acceleration << t.force_bounds
    wbc = legato.WholeBodyController(ctrl.model, ctrl.contacts, stack)
    assert wbc.compute() in SOLVED
    return wbc.contact_forces.reshape(4, 3)


def test_friction_cone_holds_when_the_task_asks_for_more():
    """A linear task demands a large sideways force; the cone caps it at sqrt(2)/2 mu f_n."""
    ctrl = legato.make_controller("hyq", stack="S1")
    stand(ctrl)
    mu = 0.3
    for i in range(4):
        ctrl.contacts.set_friction(i, mu)
    F = pushed_sideways(ctrl)
    k = np.sqrt(0.5) * mu
    assert np.all(np.abs(F[:, 0]) <= k * F[:, 2] + 1e-6)
    assert np.any(np.abs(F[:, 0]) >= k * F[:, 2] - 1e-3)  # the cone is active: the task wanted more


def test_friction_margin_narrows_the_cone():
    """A margin of m rad narrows the cone's half-angle: the QP's forces obey mu' = tan(atan(mu) - m),
    and the task, which wants more, is held exactly at the narrowed cone's edge."""
    ctrl = legato.make_controller("hyq", stack="S1")
    stand(ctrl)
    mu, margin = 0.5, 0.15
    for i in range(4):
        ctrl.contacts.set_friction(i, mu)
        ctrl.contacts.set_friction_margin(i, margin)
    p = ctrl.contacts.parameters(0)
    assert p.friction == mu and p.friction_margin == margin
    assert p.effective_friction == pytest.approx(np.tan(np.arctan(mu) - margin), rel=1e-12)
    F = pushed_sideways(ctrl)
    k = np.sqrt(0.5) * np.tan(np.arctan(mu) - margin)
    assert np.all(np.abs(F[:, 0]) <= k * F[:, 2] + 1e-6)
    assert np.any(np.abs(F[:, 0]) >= k * F[:, 2] - 1e-3)
    # Setting mu again keeps a margin it still admits; a margin outside [0, atan(mu)) is refused.
    ctrl.contacts.set_friction(0, 0.4)
    assert ctrl.contacts.parameters(0).friction_margin == margin
    for bad in (-0.1, float(np.arctan(0.4)), 2.0, float("nan")):
        with pytest.raises(legato.errors.InvalidParameterError, match="friction margin must be in"):
            ctrl.contacts.set_friction_margin(0, bad)


def test_normal_force_limit_for_smooth_unloading():
    ctrl = legato.make_controller("hyq", stack="S1")
    ctrl.contacts.set_normal_force_limit(0, 50.0)
    stand(ctrl)
    F = ctrl.wbc.contact_forces.reshape(4, 3)
    assert F[0, 2] <= 50.0 + 1e-6
    lo, hi = ctrl.contacts.effective_bounds(0)
    assert hi[2] == 50.0 and lo[2] == 20.0


def test_orientation_feedback_reduces_the_error():
    """Sign check of Eq. 8 with footnote 8's error: the commanded angular acceleration points
    from the measured orientation to the desired one."""
    ctrl = legato.make_controller("hyq", stack="S3")
    ctrl.tasks.orientation.set_reference_rpy(0.1, 0.0, 0.0, legato.OrientationFrame.WORLD)
    stand(ctrl)
    omega_dot = ctrl.model.base_orientation_jacobian @ ctrl.wbc.joint_accelerations
    assert omega_dot[0] > 1.0  # rolls toward +0.1 rad
    e = legato.orientation_error_world(IDENTITY, np.array([np.sin(0.05), 0, 0, np.cos(0.05)]))
    np.testing.assert_allclose(e, [0.1, 0, 0], atol=1e-12)


def test_postural_feedback_reduces_the_error():
    ctrl = legato.make_controller("hyq", stack="S1")
    ctrl.contacts.set_stance(0, False)  # LF leg free: its joints follow the postural task
    q_ref = ctrl.profile.nominal_posture.copy()
    ctrl.tasks.posture.set_reference(q_ref, np.zeros(12))
    q = q_ref.copy()
    q[1] -= 0.2  # LF HFE below its reference
    for _ in range(2):
        ctrl.wbc.update(IDENTITY, np.zeros(3), q, np.zeros(12))
    assert ctrl.wbc.joint_accelerations[6 + 1] > 0.0
    v = np.zeros(12)
    v[1] = 1.0  # moving away from the velocity reference 0: damping opposes
    ctrl.wbc.update(IDENTITY, np.zeros(3), q_ref, v)
    assert ctrl.wbc.joint_accelerations[6 + 1] < 0.0


def test_impedance_gain_mode_reads_gains_as_stiffness():
    """Eq. A3 on each leg: the postural reference is M_ll^-1 tau_r, the leg's own inertia block;
    one leg in impedance mode leaves the others' acceleration gains alone."""
    ctrl = legato.make_controller("hyq", stack="S1")
    post = ctrl.tasks.posture
    model = ctrl.model
    q = ctrl.profile.nominal_posture.copy()
    q[[1, 2, 7]] += [0.05, 0.1, -0.08]
    model.update(IDENTITY, np.zeros(3), q, np.zeros(12))
    tau_r = post.kp * (ctrl.profile.nominal_posture - q)
    post.gain_mode = legato.PosturalGainMode.IMPEDANCE
    post.update(model, ctrl.contacts)
    expected = np.zeros(12)
    M = model.mass_matrix
    for foot in range(4):
        leg = model.leg_joints(foot)
        block = M[np.ix_([6 + j for j in leg], [6 + j for j in leg])]
        expected[leg] = np.linalg.solve(block, tau_r[leg])
        np.testing.assert_allclose(legato.leg_impedance_acceleration(model, foot, tau_r[leg]), expected[leg], rtol=1e-12)
    np.testing.assert_allclose(post.b, expected, rtol=1e-9, atol=1e-9)
    # One leg only: the others read their gains as accelerations (Eq. 9).
    post.gain_mode = legato.PosturalGainMode.ACCELERATION
    post.set_leg_gain_mode(0, legato.PosturalGainMode.IMPEDANCE)
    assert post.gain_mode == legato.PosturalGainMode.MIXED
    post.update(model, ctrl.contacts)
    lf = model.leg_joints(0)
    others = [j for j in range(12) if j not in lf]
    np.testing.assert_allclose(post.b[lf], expected[lf], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(post.b[others], tau_r[others], rtol=1e-12, atol=1e-12)
    with pytest.raises(legato.InvalidParameterError, match="not Mixed"):
        post.set_leg_gain_mode(1, legato.PosturalGainMode.MIXED)


def test_failed_qp_keeps_last_good_torques():
    ctrl = legato.make_controller("hyq", stack="S1")
    layout = legato.VariableLayout.of(ctrl.model)
    # A user equality on LF's normal force, given twice: consistent (200 N and 200 N), then
    # contradictory (100 N and 200 N: infeasible).
    pin_fz = legato.LinearConstraint(layout, legato.Constraint.Type.EQUALITY, 2, "pin_fz")
    C = np.zeros((2, layout.nx))
    C[:, 20] = 1.0
    pin_fz.set(C, np.array([200.0, 200.0]), np.array([200.0, 200.0]))
    stack = legato.s1(ctrl.tasks) << pin_fz
    wbc = legato.WholeBodyController(ctrl.model, ctrl.contacts, stack)
    # A controller with no good tick yet answers zero torques.
    fresh = legato.WholeBodyController(ctrl.model, ctrl.contacts, stack)
    pin_fz.set(C, np.array([100.0, 200.0]), np.array([100.0, 200.0]))
    ctrl.model.update(IDENTITY, np.zeros(3), ctrl.profile.nominal_posture, np.zeros(12))
    assert fresh.compute() == TickStatus.FAILED
    np.testing.assert_array_equal(fresh.torques, np.zeros(12))
    # A good tick...
    pin_fz.set(C, np.array([200.0, 200.0]), np.array([200.0, 200.0]))
    assert wbc.compute() == TickStatus.OK
    assert wbc.contact_forces[2] == pytest.approx(200.0, abs=1e-6)
    good_tau, good_x = wbc.torques.copy(), wbc.solution.copy()
    assert np.abs(good_tau).max() > 1.0
    # ... then, at another state, an infeasible one: the output is the good tick's, exactly.
    pin_fz.set(C, np.array([100.0, 200.0]), np.array([100.0, 200.0]))
    q = ctrl.profile.nominal_posture + 0.05
    ctrl.model.update(IDENTITY, np.array([0.1, 0.0, 0.0]), q, np.full(12, 0.3))
    assert wbc.compute() == TickStatus.FAILED
    assert wbc.level_result(0).status != QpStatus.SOLVED
    np.testing.assert_array_equal(wbc.torques, good_tau)
    np.testing.assert_array_equal(wbc.solution, good_x)


def test_active_set_backend_agrees_with_proxqp():
    a = legato.make_controller("hyq", stack="S3", backend="proxqp")
    b = legato.make_controller("hyq", stack="S3", backend="activeset")
    for c in (a, b):
        c.contacts.set_stance(0, False)
        c.tasks.orientation.set_reference_rpy(0.05, 0.0, 0.0)
    assert stand(a) == TickStatus.OK and stand(b) == TickStatus.OK
    np.testing.assert_allclose(a.wbc.torques, b.wbc.torques, atol=1e-2)


def test_qpoases_backend_agrees_with_proxqp():
    if "qpoases" not in legato.available_qp_backends():
        pytest.skip("this build has no qpOASES")
    a = legato.make_controller("hyq", stack="S3", backend="proxqp")
    b = legato.make_controller("hyq", stack="S3", backend="qpoases")
    a.contacts.set_stance(2, False)
    b.contacts.set_stance(2, False)
    assert stand(a) == TickStatus.OK and stand(b) == TickStatus.OK
    np.testing.assert_allclose(a.wbc.torques, b.wbc.torques, atol=1e-2)


def test_incremental_elimination_solves_the_same_cascade():
    """S3's levels take the elimination of the level above (HqpSettings.incremental_elimination,
    the default) and its active constraints as hints (QpSettings.active_set_hints), and find the
    solutions of the elimination of every stacked row from scratch, in the most-violated order."""
    from legato.bench import random_states

    a = legato.make_controller("hyq", stack="S3")
    b = legato.make_controller("hyq", stack="S3", incremental_elimination=False)
    assert a.wbc.n_levels == 3
    worst, checked = 0.0, 0
    for quat, omega, q, v, stance in random_states(a, 300, seed=11):
        for c in (a, b):
            for f in range(4):
                c.contacts.set_stance(f, f in stance)
        sa, sb = a.wbc.update(quat, omega, q, v), b.wbc.update(quat, omega, q, v)
        assert sa == sb
        if sa not in SOLVED:
            continue
        for k in range(3):
            xa, xb = np.array(a.wbc.level_solution(k)), np.array(b.wbc.level_solution(k))
            worst = max(worst, np.abs(xa - xb).max() / (1.0 + np.abs(xb).max()))
        checked += 1
    assert checked >= 290
    assert worst < 1e-8


def test_warm_start_from_the_last_tick_solves_the_same_qps():
    """QpSettings.active_set_warm_start (the default with activeset) first tries the constraints
    active at the back-end's previous solution: on a smooth sequence of states (1 ms apart, a
    trot's stance pairs) the solutions are those of cold solves and take fewer dual steps; after
    reset_warm_start a solve is cold again."""
    a = legato.make_controller("hyq", stack="S1")
    b = legato.make_controller("hyq", stack="S1", active_set_warm_start=False)
    q0 = np.array(a.profile.nominal_posture)
    rng = np.random.default_rng(5)
    phase = rng.uniform(0, 2 * np.pi, (4, 12))
    its = {"warm": 0, "cold": 0}
    worst = 0.0
    for k in range(600):
        t = 1e-3 * k
        stance = (0, 3) if (k // 150) % 2 else (1, 2)
        quat = np.r_[0.04 * np.sin(3 * t + phase[0, :3]), 1.0]
        omega = 0.3 * np.cos(3 * t + phase[1, :3])
        q = q0 + 0.15 * np.sin(4 * t + phase[2])
        v = 0.6 * np.cos(4 * t + phase[3])
        for c in (a, b):
            for f in range(4):
                c.contacts.set_stance(f, f in stance)
        assert a.wbc.update(quat, omega, q, v) == b.wbc.update(quat, omega, q, v)
        xa, xb = np.array(a.wbc.level_solution(0)), np.array(b.wbc.level_solution(0))
        worst = max(worst, np.abs(xa - xb).max() / (1.0 + np.abs(xb).max()))
        its["warm"] += a.wbc.level_result(0).iterations
        its["cold"] += b.wbc.level_result(0).iterations
    assert worst < 1e-9
    assert its["warm"] < 0.9 * its["cold"], its
    # Reset: the next solve is cold, step for step.
    a.wbc.reset_warm_start()
    for c in (a, b):
        c.wbc.update(quat, -omega, q0, -v)
    assert a.wbc.level_result(0).iterations == b.wbc.level_result(0).iterations
