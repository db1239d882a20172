"""Benchmarks: the WBC tick, cold (random stance states, 2-4 feet) and warm (a closed-loop trot);
the closed-loop real-time factor. (Other QP solvers on the same QPs: legato.bench_qp.)"""
from __future__ import annotations

import time

import numpy as np

import legato
from legato import TickStatus


def random_states(ctrl, n_states: int, seed: int = 0):
    """`n_states` random states about the nominal posture, each with 2, 3 or 4 feet in stance:
    (quat, omega, q, v, stance feet)."""
    rng = np.random.default_rng(seed)
    q0 = ctrl.profile.nominal_posture
    nf, nj = ctrl.model.n_feet, len(q0)
    stances = [rng.permutation(nf)[: rng.integers(2, nf + 1)] for _ in range(n_states)]
    for i in range(n_states):
        quat = np.r_[0.05 * rng.standard_normal(3), 1.0]
        omega = 0.2 * rng.standard_normal(3)
        q = q0 + 0.05 * rng.standard_normal(nj)
        v = 0.3 * rng.standard_normal(nj)
        yield quat, omega, q, v, stances[i]


def bench_wbc(n_states: int = 3000, robot: str = "hyq", seed: int = 0, backend: str = "activeset") -> dict:
    """Cold ticks: random stance states (each unrelated to the one before)."""
    results = {}
    for stack in ("S1", "S3"):
        ctrl = legato.make_controller(robot, stack=stack, backend=backend)
        rows = []
        wbc = ctrl.wbc
        ok = clipped = 0
        for quat, omega, q, v, stance in random_states(ctrl, n_states, seed):
            for f in range(ctrl.model.n_feet):
                ctrl.contacts.set_stance(f, f in stance)
            wbc.reset_warm_start()  # cold: the previous (unrelated) state's active set is no hint
            t0 = time.perf_counter()
            status = wbc.update(quat, omega, q, v)
            t1 = time.perf_counter()
            ok += status in (TickStatus.OK, TickStatus.CLIPPED)  # solved; CLIPPED: torques at the limits
            clipped += status == TickStatus.CLIPPED
            t = wbc.timings
            rows.append(((t1 - t0) * 1e6, t.model_update_us, t.tasks_us + t.qp_build_us, t.qp_solve_us))
        a = np.array(rows[50:])  # skip warm-up
        results[stack] = dict(
            backend=backend,
            ok=ok, clipped=clipped, n=n_states,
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
            f"{stack} [{r['backend']}] cold (random states) tick (from Python) median {tot[0]:.1f} us, p99 {tot[1]:.1f} us, max {tot[2]:.1f} us | "
            f"model median {mod[0]:.1f} us | tasks+QP build median {bld[0]:.1f} us | "
            f"QP solve median {sol[0]:.1f} us, p99 {sol[1]:.1f} us | {r['ok']}/{r['n']} ticks solved "
            f"({r['clipped']} with torques clipped to the limits)"
        )


def bench_wbc_warm(robot: str = "hyq", stacks=("S1", "S3"), duration: float = 10.0, vx: float = 0.5,
                   backend: str = "activeset") -> dict:
    """Warm ticks: the locomotion controller in a closed-loop trot (MuJoCo in the loop), each tick
    1 ms of motion after the one before. The split from the controller's own timers: model
    (Pinocchio), walking pattern generator, WBC assembly (tasks and QP build) and QP solve."""
    from legato.locomotion import make_locomotion
    from legato.sim.runner import CommandSchedule, Simulation

    results = {}
    for stack in stacks:
        sim = Simulation(robot, make_locomotion(robot, stack=stack, backend=backend))
        res = sim.run(duration, CommandSchedule.constant("trot", vx=vx))
        c = res.arrays["controller"]
        col = res.columns["controller"].index
        walk = res.t >= res.walk_start + min(1.0, duration / 2)  # at speed
        tot, mod, wpg = (c[walk, col(k)] for k in ("time_total_us", "time_model_us", "time_wpg_us"))
        wbc, sol = c[walk, col("time_wbc_us")], c[walk, col("time_qp_solve_us")]
        pct = lambda v: np.percentile(v, [50, 99, 100])  # noqa: E731
        results[stack] = dict(backend=backend, n=int(walk.sum()), fell=bool(res.summary["fell"]), total=pct(tot),
                              model=pct(mod), wpg=pct(wpg), build=pct(wbc - sol), solve=pct(sol))
    return results


def print_bench_warm(results: dict) -> None:
    for stack, r in results.items():
        tot, mod, wpg, bld, sol = r["total"], r["model"], r["wpg"], r["build"], r["solve"]
        print(f"{stack} [{r['backend']}] warm (closed-loop trot, C++ timers, {r['n']} ticks"
              f"{', FELL' if r['fell'] else ''}): controller tick median {tot[0]:.1f} us, p99 {tot[1]:.1f} us | "
              f"model {mod[0]:.1f} | WPG {wpg[0]:.1f} | WBC assembly {bld[0]:.1f} | QP solve {sol[0]:.1f} "
              f"(p99 {sol[1]:.1f}); WBC tick without the WPG {tot[0] - wpg[0]:.1f} us")


def bench_loop(robot: str = "hyq", duration: float = 20.0, stacks=("S1", "S3"), repeats: int = 3,
               vx: float = 0.3, out=None, loops=("python", "cpp")) -> list[dict]:
    """Closed-loop real-time factor of a headless trot (MuJoCo + controller + the loop), with
    and without per-tick logging, for the Python loop and the C++ one (same runs, one after the
    other, so their ratio is measured in one run), and the controller's own time per tick."""
    import sys

    from legato.sim.runner import CommandSchedule, Simulation, cpp_loop_available

    out = out or sys.stdout
    loops = [lp for lp in loops if lp != "cpp" or cpp_loop_available()]
    rows = []
    print(f"closed loop, {robot} trot at {vx} m/s, {duration:.0f} s walking after a 3 s stand-up, "
          f"{repeats} runs each (median of runs)", file=out)
    print(f"{'stack':5s} {'loop':6s} {'log':4s} {'RTF':>6s} {'wall s':>7s} {'ctrl median us':>15s} {'ctrl p99 us':>12s} "
          f"{'model us':>9s} {'wpg us':>7s} {'rest us':>8s}", file=out)
    for stack in stacks:
        for log in (True, False):
            for loop in loops:
                rtf, wall, med, p99, wpg, rest, model = [], [], [], [], [], [], []
                for _ in range(repeats):
                    sim = Simulation(robot, stack=stack)
                    schedule = CommandSchedule.constant("trot", vx=vx)
                    res = sim.run(duration, schedule, log=log, loop=loop)
                    rtf.append(res.summary["real_time_factor"])
                    wall.append(res.summary["wall_s"])
                    if log:
                        c = res.arrays["controller"]
                        col = res.columns["controller"].index
                        walk = res.t >= res.walk_start
                        total = c[walk, col("time_total_us")]
                        med.append(np.median(total))
                        p99.append(np.percentile(total, 99))
                        wpg.append(np.median(c[walk, col("time_wpg_us")]))
                        model.append(np.median(c[walk, col("time_model_us")]))
                        rest.append(1e6 * res.summary["wall_s"] / len(res.t) - np.mean(c[:, col("time_total_us")]))
                row = {"stack": stack, "loop": loop, "log": log, "real_time_factor": float(np.median(rtf)),
                       "wall_s": float(np.median(wall))}
                if med:
                    row.update(controller_median_us=float(np.median(med)), controller_p99_us=float(np.median(p99)),
                               wpg_median_us=float(np.median(wpg)), model_median_us=float(np.median(model)),
                               other_us_per_tick=float(np.median(rest)))
                rows.append(row)
                print(f"{stack:5s} {loop:6s} {'yes' if log else 'no':4s} {row['real_time_factor']:6.1f} {row['wall_s']:7.2f} "
                      + (f"{row['controller_median_us']:15.1f} {row['controller_p99_us']:12.1f} {row['model_median_us']:9.1f} "
                         f"{row['wpg_median_us']:7.1f} {row['other_us_per_tick']:8.1f}" if med else ""), file=out, flush=True)
    by = {(r["stack"], r["log"], r["loop"]): r["real_time_factor"] for r in rows}
    for stack in stacks:
        for log in (True, False):
            if (stack, log, "cpp") in by and (stack, log, "python") in by:
                print(f"{stack} {'with' if log else 'without'} log: C++ loop x{by[stack, log, 'cpp'] / by[stack, log, 'python']:.2f} "
                      f"the Python loop's real-time factor", file=out)
    return rows
