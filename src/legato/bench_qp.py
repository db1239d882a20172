"""The whole-body QPs solved by other solvers: `legato bench wbc --compare`.

The QPs are recorded from HyQ's controller, every level of the cascade: cold (random stance
states, as `legato bench wbc`) and warm (a closed-loop trot, MuJoCo in the loop). Each is solved
by Legato's back-end (timed in C++ and from Python), by DAQP (its own timer, and from Python) and
by quadprog (from Python); eiquadprog, a C++ library, is timed by the C++ benchmark
`legato_bench_qp` on the same QPs written with `write_qps` (`--dump FILE`).

The solvers get the problem as it is: min 1/2 x'Hx + g'x s.t. A x = b, l <= C x <= u,
lb <= x <= ub, with the equalities of the higher levels (Eq. 13, possibly redundant) and the
swing feet's fixed forces (lb = ub) left in. Legato's back-end reads the least-squares form of
the cost (as in the cascade); the others read H.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

import legato

INF = 1e20  # Legato's NO_BOUND


@dataclass
class RecordedQp:
    kind: str  # "cold" or "warm"
    stack: str
    level: int
    problem: object  # legato.QpProblem (a copy)
    arrays: dict = field(default_factory=dict)

    def __post_init__(self):
        p = self.problem
        self.arrays = {k: np.array(getattr(p, k), dtype=float) for k in ("H", "g", "A", "b", "C", "l", "u", "lb", "ub")}


def record_qps(robot: str = "hyq", stacks=("S1", "S3"), n_cold: int = 200, warm_duration: float = 3.0,
               every: int = 10, seed: int = 0, vx: float = 0.5) -> list[RecordedQp]:
    """QPs of every level: n_cold random stance states per stack, and every `every`-th tick of a
    closed-loop trot at `vx` m/s, `warm_duration` s of walking."""
    from legato.bench import random_states
    from legato.sim.runner import CommandSchedule, Simulation

    out = []
    for stack in stacks:
        ctrl = legato.make_controller(robot, stack=stack)
        wbc = ctrl.wbc
        for quat, omega, q, v, stance in random_states(ctrl, n_cold, seed):
            for f in range(ctrl.model.n_feet):
                ctrl.contacts.set_stance(f, f in stance)
            wbc.update(quat, omega, q, v)
            out.extend(RecordedQp("cold", stack, k, wbc.problem(k)) for k in range(wbc.n_levels)
                       if wbc.level_result(k).status == legato.QpStatus.SOLVED)
        sim = Simulation(robot, stack=stack, seed=seed)
        walk_tick = int(round(3.0 / sim.dt))

        def grab(s, k, _out=out, _stack=stack, _walk=walk_tick):
            if k >= _walk and k % every == 0:
                w = s.ctrl.wbc
                _out.extend(RecordedQp("warm", _stack, j, w.problem(j)) for j in range(w.n_levels)
                            if w.level_result(j).status == legato.QpStatus.SOLVED)

        sim.run(warm_duration, CommandSchedule.constant("trot", vx=vx), log=False, viewer=grab)
    return out


def _daqp_form(a: dict):
    n = a["g"].size
    A = np.vstack([a["A"], a["C"]])
    hi = np.concatenate([a["ub"], a["b"], a["u"]])
    lo = np.concatenate([a["lb"], a["b"], a["l"]])
    for v in (hi, lo):  # Legato's NO_BOUND (or inf) is DAQP's 1e30
        far = np.abs(v) >= INF
        v[far] = 1e30 * np.sign(v[far])
    sense = np.zeros(hi.size, dtype=np.int32)
    sense[n:n + a["b"].size] = 5  # equalities
    sense[:n][a["lb"] == a["ub"]] = 5  # fixed variables
    return (np.ascontiguousarray(a["H"]), np.ascontiguousarray(a["g"]), np.ascontiguousarray(A),
            np.ascontiguousarray(hi), np.ascontiguousarray(lo), sense)


def _quadprog_form(a: dict):
    """quadprog: min 1/2 x'Gx - a'x s.t. C'x >= b, the first meq rows equalities."""
    n = a["g"].size
    fixed = a["lb"] == a["ub"]
    eq = [a["A"], np.eye(n)[fixed]]
    beq = [a["b"], a["lb"][fixed]]
    rows, rhs = [], []
    for Ci, lo, hi in ((a["C"], a["l"], a["u"]), (np.eye(n)[~fixed], a["lb"][~fixed], a["ub"][~fixed])):
        keep = lo > -INF
        rows.append(Ci[keep])
        rhs.append(lo[keep])
        keep = hi < INF
        rows.append(-Ci[keep])
        rhs.append(-hi[keep])
    Cq = np.vstack(eq + rows)
    bq = np.concatenate(beq + rhs)
    return a["H"], -a["g"], np.ascontiguousarray(Cq.T), bq, int(sum(e.shape[0] for e in eq))


def _quality(a: dict, x) -> tuple[float, float]:
    """The cost 1/2 x'Hx + g'x and the largest constraint violation of x."""
    x = np.asarray(x, dtype=float)
    cost = 0.5 * x @ a["H"] @ x + a["g"] @ x
    cx = a["C"] @ x
    viol = max(np.abs(a["A"] @ x - a["b"]).max(initial=0.0), (a["l"] - cx).max(initial=0.0),
               (cx - a["u"]).max(initial=0.0), (a["lb"] - x).max(initial=0.0), (x - a["ub"]).max(initial=0.0))
    return float(cost), float(viol)


def compare_solvers(qps: list[RecordedQp], repeats: int = 3) -> dict:
    """Median solve times [us] per (kind, stack) and solver; for each solver the largest constraint
    violation of its solutions and how far its cost lies above Legato's (median and worst,
    relative to 1 + |Legato's cost|), over the QPs it solved."""
    solvers = {}
    try:
        import daqp
    except ImportError:
        daqp = None
    try:
        import quadprog
    except ImportError:
        quadprog = None
    rows = {}
    for r in qps:
        a = r.arrays
        key = (r.kind, r.stack)
        d = rows.setdefault(key, {"n_qps": 0, "legato_cpp": [], "legato_py": [], "daqp_own": [], "daqp_py": [],
                                  "quadprog_py": [], "daqp_fail": 0, "quadprog_fail": 0, "legato_fail": 0,
                                  "legato_viol": 0.0, "daqp_viol": 0.0, "quadprog_viol": 0.0, "daqp_gap": [],
                                  "quadprog_gap": []})
        d["n_qps"] += 1
        shape = (a["g"].size, a["b"].size, a["l"].size)
        s = solvers.get(shape)
        if s is None:
            cold = legato.QpSettings()
            cold.active_set_warm_start = False  # repeated solves of one QP: no hints from the last
            s = solvers[shape] = legato.QpSolver("activeset", *shape, cold)
        best_c, best_p = np.inf, np.inf
        for _ in range(repeats):
            t0 = time.perf_counter()
            status, x = s.solve(r.problem)
            best_p = min(best_p, (time.perf_counter() - t0) * 1e6)
            best_c = min(best_c, s.solve_us)
        if status != legato.QpStatus.SOLVED:
            d["legato_fail"] += 1
            continue
        d["legato_cpp"].append(best_c)
        d["legato_py"].append(best_p)
        cost_l, viol = _quality(a, x)
        d["legato_viol"] = max(d["legato_viol"], viol)

        def judge(name, xs, _d=d, _a=a, _c=cost_l):
            c, v = _quality(_a, xs)
            _d[name + "_viol"] = max(_d[name + "_viol"], v)
            _d[name + "_gap"].append((c - _c) / (1.0 + abs(_c)))
        if daqp is not None:
            H, g, A, hi, lo, sense = _daqp_form(a)
            bo, bp = np.inf, np.inf
            for _ in range(repeats):
                t0 = time.perf_counter()
                xd, _, flag, info = daqp.solve(H, g, A, hi, lo, sense.copy())
                bp = min(bp, (time.perf_counter() - t0) * 1e6)
                bo = min(bo, (info["solve_time"] + info["setup_time"]) * 1e6)
            if flag == 1:
                d["daqp_own"].append(bo)
                d["daqp_py"].append(bp)
                judge("daqp", xd)
            else:
                d["daqp_fail"] += 1
        if quadprog is not None:
            G, av, Cq, bq, meq = _quadprog_form(a)
            bp = np.inf
            try:
                for _ in range(repeats):
                    t0 = time.perf_counter()
                    xq = quadprog.solve_qp(G, av, Cq, bq, meq)[0]
                    bp = min(bp, (time.perf_counter() - t0) * 1e6)
                d["quadprog_py"].append(bp)
                judge("quadprog", xq)
            except ValueError:  # "constraints are inconsistent" (redundant equalities)
                d["quadprog_fail"] += 1
    return rows


def print_comparison(rows: dict, out=None) -> None:
    import sys

    out = out or sys.stdout
    med = lambda v: float(np.median(v)) if v else float("nan")  # noqa: E731
    print("QP solve per level: median time [us] (x ratio to Legato's back-end timed the same way); "
          "failed QPs; worst constraint violation; cost above Legato's (median / worst, relative)", file=out)
    for (kind, stack), d in rows.items():
        lc, lp = med(d["legato_cpp"]), med(d["legato_py"])
        do, dp, qp = med(d["daqp_own"]), med(d["daqp_py"]), med(d["quadprog_py"])
        gap = lambda v: f"{med(v):+.1e} / {max(v, default=float('nan')):+.1e}"  # noqa: E731
        print(f"{kind} {stack}, {d['n_qps']} QPs: Legato {lc:.1f} (C++ timer), {lp:.1f} (from Python), "
              f"failed {d['legato_fail']}, violation {d['legato_viol']:.0e}", file=out)
        print(f"    DAQP {do:.1f} (own timer, x{do / lc:.2f}), {dp:.1f} (from Python, x{dp / lp:.2f}), "
              f"failed {d['daqp_fail']}, violation {d['daqp_viol']:.0e}, cost {gap(d['daqp_gap'])}", file=out)
        print(f"    quadprog {qp:.1f} (from Python, x{qp / lp:.2f}), failed {d['quadprog_fail']}, "
              f"violation {d['quadprog_viol']:.0e}, cost {gap(d['quadprog_gap'])}", file=out)


def write_qps(qps: list[RecordedQp], path) -> None:
    """The QPs as raw doubles for `legato_bench_qp`: per QP, a header (kind 0 cold / 1 warm,
    stack 1 or 3, level, n, n_eq, n_in) then H, g, A, b, C, l, u, lb, ub, row-major."""
    with open(path, "wb") as f:
        for r in qps:
            a = r.arrays
            hdr = np.array([r.kind == "warm", int(r.stack[1]), r.level, a["g"].size, a["b"].size, a["l"].size],
                           dtype=np.float64)
            hdr.tofile(f)
            for k in ("H", "g", "A", "b", "C", "l", "u", "lb", "ub"):
                np.ascontiguousarray(a[k], dtype=np.float64).tofile(f)
