"""WBC benchmark: time per tick for HyQ over randomized stance states (2, 3 and 4 feet)."""
from __future__ import annotations

import time

import numpy as np

import legato
from legato import TickStatus


def bench_wbc(n_states: int = 3000, robot: str = "hyq", seed: int = 0, backend: str = "activeset") -> dict:
    rng = np.random.default_rng(seed)
    results = {}
    for stack in ("S1", "S3"):
        ctrl = legato.make_controller(robot, stack=stack, backend=backend)
        q0 = ctrl.profile.nominal_posture
        stances = [rng.permutation(4)[: rng.integers(2, 5)] for _ in range(n_states)]
        rows = []
        wbc = ctrl.wbc
        ok = 0
        for i in range(n_states):
            for f in range(4):
                ctrl.contacts.set_stance(f, f in stances[i])
            quat = np.r_[0.05 * rng.standard_normal(3), 1.0]
            omega = 0.2 * rng.standard_normal(3)
            q = q0 + 0.05 * rng.standard_normal(12)
            v = 0.3 * rng.standard_normal(12)
            t0 = time.perf_counter()
            status = wbc.update(quat, omega, q, v)
            t1 = time.perf_counter()
            ok += status == TickStatus.OK
            t = wbc.timings
            rows.append(((t1 - t0) * 1e6, t.model_update_us, t.tasks_us + t.qp_build_us, t.qp_solve_us))
        a = np.array(rows[50:])  # skip warm-up
        results[stack] = dict(
            backend=backend,
            ok=ok, n=n_states,
            total=np.percentile(a[:, 0], [50, 99, 100]),
            model=np.percentile(a[:, 1], [50, 99, 100]),
            build=np.percentile(a[:, 2], [50, 99, 100]),
            solve=np.percentile(a[:, 3], [50, 99, 100]),
        )
    return results


def print_bench(results: dict) -> None:
    for stack, r in results.items():
        tot, mod, bld, sol = r["total"], r["model"], r["build"], r["solve"]
        print(
            f"{stack} [{r['backend']}] tick (from Python) median {tot[0]:.1f} us, p99 {tot[1]:.1f} us, max {tot[2]:.1f} us | "
            f"model median {mod[0]:.1f} us | tasks+QP build median {bld[0]:.1f} us | "
            f"QP solve median {sol[0]:.1f} us, p99 {sol[1]:.1f} us | {r['ok']}/{r['n']} ticks ok"
        )
