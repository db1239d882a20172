"""QP back-ends on random problems against DAQP, an independent dual active-set solver."""
import numpy as np
import pytest
import qpsolvers

import legato
from legato import QpStatus

BACKENDS = [b for b in legato.available_qp_backends() if b != "qpoases"]
BIG = 1e20


def random_qp(rng, n=20, n_eq=5, n_in=15, fixed=3, rank_deficient=False):
    """A feasible QP: constraints built around a known feasible point x0."""
    F = rng.standard_normal((n + 5, n))
    H = F.T @ F + 1e-3 * np.eye(n)
    g = rng.standard_normal(n) * 10
    x0 = rng.standard_normal(n)
    A = rng.standard_normal((n_eq, n))
    if rank_deficient and n_eq >= 2:
        A[-1] = A[0] + A[1]  # a redundant, consistent row
        A = np.vstack([A, np.zeros((1, n))])  # and a zero row, like a swing foot's
    b = A @ x0
    C = rng.standard_normal((n_in, n))
    Cx = C @ x0
    l = Cx - rng.uniform(0.0, 1.0, n_in)
    u = Cx + rng.uniform(0.0, 1.0, n_in)
    l[::4] = -BIG  # one-sided rows
    lb = x0 - rng.uniform(0.0, 2.0, n)
    ub = x0 + rng.uniform(0.0, 2.0, n)
    lb[:fixed] = ub[:fixed] = x0[:fixed]  # fixed variables
    lb[-2:] = -BIG
    ub[-2:] = BIG
    return H, g, A, b, C, l, u, lb, ub


def daqp(H, g, A, b, C, l, u, lb, ub):
    G = np.vstack([C, -C])
    h = np.r_[u, -l]
    keep = np.abs(h) < 1e19
    return qpsolvers.solve_qp(H, g, G[keep], h[keep], A, b, np.maximum(lb, -1e10), np.minimum(ub, 1e10), solver="daqp")


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("rank_deficient", [False, True])
def test_random_qps_match_daqp(backend, rank_deficient):
    rng = np.random.default_rng(17)
    for trial in range(30):
        qp = random_qp(rng, rank_deficient=rank_deficient)
        status, x = legato.solve_qp(*qp, backend=backend)
        assert status == QpStatus.SOLVED, (trial, status)
        x_ref = daqp(*qp)
        assert x_ref is not None
        H, g, A, b, C, l, u, lb, ub = qp
        # strictly convex: the solution is unique
        np.testing.assert_allclose(x, x_ref, atol=1e-5 * max(1.0, np.abs(x_ref).max()))
        assert np.abs(A @ x - b).max() < 1e-7
        assert np.all(C @ x <= u + 1e-7) and np.all(C @ x >= l - 1e-7)
        assert np.all(x <= ub + 1e-7) and np.all(x >= lb - 1e-7)


def test_active_set_reports_infeasible_problems():
    rng = np.random.default_rng(3)
    H, g, A, b, C, l, u, lb, ub = random_qp(rng)
    # inequality rows that contradict each other: c.x >= 1 and c.x <= -1
    C2 = np.vstack([C, C[:1]])
    l2 = np.r_[l, 1.0]
    u2 = np.r_[u, 1.0]
    l2[0], u2[0] = -BIG, -1.0
    status, _ = legato.solve_qp(H, g, A, b, C2, l2, u2, lb, ub, backend="activeset")
    assert status == QpStatus.PRIMAL_INFEASIBLE
    # inconsistent equalities
    A2 = np.vstack([A, A[:1]])
    b2 = np.r_[b, b[0] + 1.0]
    status, _ = legato.solve_qp(H, g, A2, b2, C, l, u, lb, ub, backend="activeset")
    assert status == QpStatus.PRIMAL_INFEASIBLE


def test_solve_qp_checks_sizes():
    with pytest.raises(legato.DimensionError, match="solve_qp"):
        legato.solve_qp(np.eye(3), np.zeros(3), np.zeros((0, 3)), np.zeros(0), np.zeros((1, 2)),
                        np.zeros(1), np.zeros(1), np.zeros(3), np.zeros(3))


@pytest.fixture(scope="module")
def recorded_qps():
    from legato.bench_qp import record_qps

    return record_qps("hyq", ("S1", "S3"), n_cold=15, warm_duration=0.6, every=40)


def test_wbc_qps_by_other_solvers(recorded_qps):
    """`legato bench wbc --compare` on the controller's own QPs (cold and closed loop, every
    level): Legato's back-end solves them all, within the constraints, at a cost no other solver
    beats; DAQP solves (nearly) all of them too."""
    from legato.bench_qp import compare_solvers

    assert {(r.kind, r.stack) for r in recorded_qps} == {(k, s) for k in ("cold", "warm") for s in ("S1", "S3")}
    rows = compare_solvers(recorded_qps, repeats=1)
    for key, d in rows.items():
        assert d["legato_fail"] == 0, key
        assert d["legato_viol"] < 1e-7, key
        assert len(d["daqp_gap"]) >= 0.9 * d["n_qps"], key
        # relative cost above Legato's: never below it by more than rounding
        assert min(d["daqp_gap"]) > -1e-8, key
        if d["quadprog_gap"]:
            assert min(d["quadprog_gap"]) > -1e-8, key
        assert d["legato_cpp"] and np.median(d["legato_cpp"]) > 0.0


def test_bench_qp_cpp_reads_the_dump(recorded_qps, tmp_path):
    """The C++ comparison (Legato and eiquadprog) on the same QPs, when the C++ build is there."""
    import pathlib
    import subprocess

    from legato.bench_qp import write_qps

    exe = pathlib.Path(__file__).resolve().parents[1] / "_build" / "cpp" / "legato_bench_qp"
    if not exe.exists():
        pytest.skip("the C++ benchmarks are not built (scripts/test.sh builds them)")
    path = tmp_path / "qps.bin"
    write_qps(recorded_qps, path)
    out = subprocess.run([str(exe), str(path), "1"], capture_output=True, text=True, check=True).stdout
    lines = [ln for ln in out.splitlines() if " QPs: Legato " in ln]
    assert len(lines) == 4
    n = {ln.split(",")[0]: int(ln.split(", ")[1].split()[0]) for ln in lines}
    expect = {}
    for r in recorded_qps:
        k = f"{r.kind} {r.stack}"
        expect[k] = expect.get(k, 0) + 1
    assert n == expect
    assert all("(failed 0)" in ln for ln in lines)
    truncated = tmp_path / "bad.bin"
    truncated.write_bytes(path.read_bytes()[:-8])
    bad = subprocess.run([str(exe), str(truncated)], capture_output=True, text=True)
    assert bad.returncode == 1 and "truncated" in bad.stderr


def test_qp_solver_checks_sizes(recorded_qps):
    p = recorded_qps[0].problem
    with pytest.raises(legato.DimensionError, match="n_eq"):
        legato.QpSolver("activeset", p.g.size, p.b.size + 1, p.l.size).solve(p)
    with pytest.raises(legato.DimensionError, match="n must be > 0"):
        legato.QpSolver("activeset", 0, 0, 0)
    s = legato.QpSolver("activeset", p.g.size, p.b.size, p.l.size)
    status, x = s.solve(p)
    assert status == QpStatus.SOLVED and s.solve_us > 0.0 and s.backend == "activeset"


def test_rows_without_bounds_are_left_out_exactly():
    """Rows of C with neither bound (a disabled constraint's, e.g. released torque limits) do not
    enter the active-set back-end's C Z: the solution equals the same QP's with those rows
    deleted, to rounding, and DAQP's."""
    rng = np.random.default_rng(23)
    for trial in range(30):
        H, g, A, b, C, l, u, lb, ub = random_qp(rng, n_in=18)
        dead = np.zeros(C.shape[0], bool)
        dead[rng.permutation(C.shape[0])[: 6 + trial % 6]] = True
        l, u = l.copy(), u.copy()
        l[dead], u[dead] = -BIG, BIG
        status, x = legato.solve_qp(H, g, A, b, C, l, u, lb, ub, backend="activeset")
        status_ref, x_kept = legato.solve_qp(H, g, A, b, C[~dead], l[~dead], u[~dead], lb, ub, backend="activeset")
        assert status == status_ref == QpStatus.SOLVED, (trial, status, status_ref)
        np.testing.assert_allclose(x, x_kept, rtol=0, atol=1e-10 * max(1.0, np.abs(x_kept).max()))
        x_ref = daqp(H, g, A, b, C, l, u, lb, ub)
        np.testing.assert_allclose(x, x_ref, atol=1e-5 * max(1.0, np.abs(x_ref).max()))


@pytest.mark.parametrize("stack", ["S1", "S3"])
def test_a_disabled_torque_limits_constraint_changes_nothing(stack):
    """TorqueLimitsConstraint.enabled = False (the locomotion controller's released limits): every
    level's solution equals the stack's without the constraint, on random stance states with warm
    starts; enabled, the torques stay within the efforts."""
    from conftest import random_state

    plain = legato.make_controller("hyq", stack=stack)
    limited = legato.make_controller("hyq", stack=stack)
    limits = legato._core.TorqueLimitsConstraint(limited.model)
    wbc = legato.WholeBodyController(limited.model, limited.contacts, limited.wbc.stack << limits)
    rng = np.random.default_rng(5)
    q0 = plain.profile.nominal_posture
    effort = np.asarray(plain.model.joint_torque_limit)
    bound = 0  # enabled and binding
    for k in range(200):
        quat, omega, q, v = random_state(rng, q0, scale=0.5)
        stance = rng.permutation(4)[: rng.integers(2, 5)]
        for ctrl in (plain, limited):
            for f in range(4):
                ctrl.contacts.set_stance(f, f in stance)
        limits.enabled = k % 3 != 0
        clipped = plain.wbc.update(quat, omega, q, v) == legato.TickStatus.CLIPPED
        status = wbc.update(quat, omega, q, v)
        assert status in (legato.TickStatus.OK, legato.TickStatus.CLIPPED)
        if limits.enabled:
            bound += clipped  # beyond the efforts without the constraint: it binds here
            assert np.all(np.abs(wbc.torques) <= effort * (1 + 1e-6))
        else:
            np.testing.assert_allclose(wbc.torques, plain.wbc.torques, rtol=0, atol=1e-8 * np.abs(plain.wbc.torques).max())
    assert bound > 10  # the enabled limits bind on some of these states
