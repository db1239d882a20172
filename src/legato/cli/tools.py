"""`legato wbc-demo`, `legato bench` and `legato cmake-prefix`."""

from __future__ import annotations

import numpy as np


def wbc_demo_command(args) -> int:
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
        for name, f in zip(ctrl.model.foot_names, F, strict=True):
            print(f"  {name:10s} force [N]  {f[0]:8.2f} {f[1]:8.2f} {f[2]:8.2f}")
        print("  torques [N m] " + " ".join(f"{x:.1f}" for x in ctrl.wbc.torques))
        print(f"  time: model {t.model_update_us:.1f} us, tasks+build {t.tasks_us + t.qp_build_us:.1f} us, "
              f"solve {t.qp_solve_us:.1f} us, total {t.total_us:.1f} us")
    return 0


def _bench_qp_cpp(qps, exe) -> None:
    """The same QPs through the C++ legato_bench_qp (Legato against eiquadprog), when it is built."""
    import pathlib
    import subprocess
    import tempfile

    from legato.bench_qp import write_qps

    path = pathlib.Path(exe) if exe else pathlib.Path("_build/cpp/legato_bench_qp")
    if not path.exists():
        print(f"(eiquadprog: no {path}; build the C++ benchmarks, e.g. with scripts/test.sh, or pass --bench-qp EXE)")
        return
    with tempfile.TemporaryDirectory() as tmp:
        dump = pathlib.Path(tmp) / "qps.bin"
        write_qps(qps, dump)
        res = subprocess.run([str(path), str(dump)], capture_output=True, text=True)
    print(res.stdout.rstrip() if res.returncode == 0 else f"legato_bench_qp failed: {res.stderr.strip()}")


def bench_command(args) -> int:
    if args.what == "wbc":
        from legato.bench import bench_wbc, bench_wbc_warm, print_bench, print_bench_warm

        for backend in args.backend:
            print_bench(bench_wbc(args.states, robot=args.robot, backend=backend))
            print_bench_warm(bench_wbc_warm(args.robot, args.stacks, args.duration, backend=backend))
        if args.compare or args.dump:
            from legato.bench_qp import compare_solvers, print_comparison, record_qps, write_qps

            qps = record_qps(args.robot, args.stacks, n_cold=min(args.states, 300))
            if args.dump:
                write_qps(qps, args.dump)
                print(f"{len(qps)} QPs written to {args.dump} (legato_bench_qp {args.dump}: Legato and eiquadprog in C++)")
            if args.compare:
                print_comparison(compare_solvers(qps))
                _bench_qp_cpp(qps, args.bench_qp)
                if args.placo:
                    from legato.bench_placo import compare_placo

                    compare_placo(args.states)
        return 0
    from legato.bench import bench_loop

    bench_loop(robot=args.robot, duration=args.duration, stacks=args.stacks, repeats=args.repeats)
    return 0


def cmake_prefix_command(args) -> int:
    import legato

    print(legato.cmake_prefix_path())
    return 0
