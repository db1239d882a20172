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
