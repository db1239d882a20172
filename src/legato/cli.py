"""The `legato` command: `legato demo` (HyQ standing, one WBC solve per stack), `legato bench wbc`."""
from __future__ import annotations

import argparse
import sys

import numpy as np


def _demo(args) -> int:
    import legato

    for stack in ("S3", "S1"):
        ctrl = legato.make_controller(args.robot, stack=stack)
        q = ctrl.profile.nominal_posture
        for _ in range(5):
            status = ctrl.wbc.update(np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3), q, np.zeros(q.size))
        F = ctrl.wbc.contact_forces.reshape(-1, 3)
        t = ctrl.wbc.timings
        print(f"== {ctrl.profile.name} standing, stack {stack}: {ctrl.wbc.stack.describe()}")
        print(f"status: {status.name}; weight {ctrl.model.total_mass * ctrl.model.gravity:.1f} N, "
              f"sum of vertical forces {F[:, 2].sum():.1f} N")
        for name, f in zip(ctrl.model.foot_names, F):
            print(f"  {name:10s} force [N]  {f[0]:8.2f} {f[1]:8.2f} {f[2]:8.2f}")
        print("  torques [N m] " + " ".join(f"{x:.1f}" for x in ctrl.wbc.torques))
        print(f"  time: model {t.model_update_us:.1f} us, tasks+build {t.tasks_us + t.qp_build_us:.1f} us, "
              f"solve {t.qp_solve_us:.1f} us, total {t.total_us:.1f} us")
    print("(walking simulation: next issue)")
    return 0


def _bench(args) -> int:
    from legato.bench import bench_wbc, print_bench

    if args.what != "wbc":
        print(f"unknown benchmark {args.what!r}; available: wbc", file=sys.stderr)
        return 2
    for backend in args.backend:
        print_bench(bench_wbc(args.states, robot=args.robot, backend=backend))
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="legato")
    sub = p.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("demo", help="HyQ standing: one WBC solve per stack")
    d.add_argument("--robot", default="hyq")
    d.set_defaults(func=_demo)
    b = sub.add_parser("bench", help="benchmarks")
    b.add_argument("what", choices=["wbc"])
    b.add_argument("--states", type=int, default=3000)
    b.add_argument("--robot", default="hyq")
    b.add_argument("--backend", nargs="+", default=["activeset"],
                   help="QP back-ends to time, one after the other in this run (e.g. activeset proxqp)")
    b.set_defaults(func=_bench)
    args = p.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
