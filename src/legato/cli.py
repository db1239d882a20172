"""The `legato` command.

    legato demo                      HyQ stands up and trots 10 s in MuJoCo; writes log + summary
    legato run --robot hyq --gait trot --vx 0.3 --duration 20 [--viewer] [--commands FILE]
    legato scenario NAME [--video]   one scenario: log, metrics, plots (and video) in runs/scenarios/
    legato scenarios [--workers N]   every scenario and the terrain matrix, in parallel; results table
    legato wbc-demo                  one whole-body solve per stack on HyQ standing
    legato bench wbc|loop            benchmarks (medians and percentiles)
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np


def _wbc_demo(args) -> int:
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
    return 0


def _noise(name: str):
    from legato.sim.runner import SensorNoise

    if name == "none":
        return SensorNoise()
    if name == "realistic":
        return SensorNoise.realistic()
    raise SystemExit(f"--noise must be 'none' or 'realistic', got {name!r}")


def print_summary(log, out=None) -> None:
    out = out or sys.stdout
    s = log.summary
    mv, mc = s["mean_velocity"], s["mean_command"]
    lines = [
        f"== {log.robot}, stack {log.stack}: {s['duration_walking_s']:.1f} s walking",
        f"  distance           {s['distance_m']:.2f} m  (displacement x {s['displacement_xy_m'][0]:+.2f}, y {s['displacement_xy_m'][1]:+.2f} m)",
        f"  mean velocity      vx {mv['vx']:+.3f} m/s  vy {mv['vy']:+.3f} m/s  yaw rate {mv['yaw_rate']:+.3f} rad/s",
        f"  mean command       vx {mc['vx']:+.3f} m/s  vy {mc['vy']:+.3f} m/s  yaw rate {mc['yaw_rate']:+.3f} rad/s",
        f"  roll error         mean |e| {s['roll_error_rad']['mean_abs']:.4f} rad, max {s['roll_error_rad']['max_abs']:.4f} rad",
        f"  pitch error        mean |e| {s['pitch_error_rad']['mean_abs']:.4f} rad, max {s['pitch_error_rad']['max_abs']:.4f} rad",
        f"  height error       mean {s['height_error_m']['mean']:+.4f} m, max |e| {s['height_error_m']['max_abs']:.4f} m",
        f"  falls              {'YES' if s['fell'] else 'none'} (non-foot contact ticks {s['non_foot_contact_ticks']})",
        f"  touch-downs        {s['touchdowns']} ({s['late_touchdowns']} ended by the timeout)",
        f"  controller / tick  median {s['controller_us']['median']:.1f} us, p99 {s['controller_us']['p99']:.1f} us, max {s['controller_us']['max']:.0f} us",
        f"  WBC                {s['wbc_degraded_ticks']} degraded, {s['wbc_failed_ticks']} failed ticks; {s['saturated_ticks']} ticks with a torque clipped",
        f"  wall time          {s['wall_s']:.1f} s (real-time factor {s['real_time_factor']:.1f})",
    ]
    print("\n".join(lines), file=out)


def _run(args) -> int:
    from legato.sim.runner import CommandPoint, CommandSchedule, Simulation, load_commands

    if args.commands:
        schedule = load_commands(args.commands)
    else:
        schedule = CommandSchedule([CommandPoint(t=0.0, vx=args.vx, vy=args.vy, yaw_rate=args.yaw_rate,
                                                 roll=args.roll, pitch=args.pitch, height=args.height,
                                                 gait=args.gait, walk=True)])
    if args.viewer:
        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            print("legato run --viewer: no display (DISPLAY and WAYLAND_DISPLAY are unset); "
                  "run headless without --viewer", file=sys.stderr)
            return 2
    sim = Simulation(args.robot, stack=args.stack, backend=args.backend, seed=args.seed,
                     noise=_noise(args.noise), start=args.start)
    quiet = args.quiet

    def progress(t, total):
        if not quiet and t > 0 and abs(t - round(t)) < 1e-9 and int(round(t)) % 5 == 0:
            x, y, z = sim.data.qpos[:3]
            print(f"  t {t:5.1f} / {total:.1f} s   base x {x:+6.2f} y {y:+6.2f} z {z:5.3f} m   "
                  f"mode {sim.ctrl.mode.name.lower()}", flush=True)

    if args.viewer:
        return _run_viewer(sim, schedule, args)
    if not quiet:
        print(f"legato run: {sim.robot}, stack {sim.stack}, {args.duration:.1f} s walking after a "
              f"{args.walk_start:.1f} s stand-up, seed {args.seed}", flush=True)
    log = sim.run(args.duration, schedule, walk_start=args.walk_start, progress=progress)
    print_summary(log)
    out = Path(args.log) if args.log else Path("runs") / f"{sim.robot}_{sim.stack}_{int(time.time())}.npz"
    path = log.save(out)
    if out.suffix == ".npz":
        out.with_suffix(".json").write_text(json.dumps(log.summary, indent=2))
    print(f"  log                {path}  (format: README, 'Run logs')")
    return 1 if log.summary["fell"] else 0


def _run_viewer(sim, schedule, args) -> int:  # pragma: no cover - needs a display
    """Interactive: MuJoCo's viewer, real time; arrows set vx / vy, ',' '.' the yaw rate,
    space stops, 't' / 'c' trot / crawl."""
    import mujoco.viewer

    from legato.locomotion import command

    # The key callback runs on the viewer's thread and only edits this dict; the simulation
    # loop applies it (the viewer keeps its callback until exit: it must not hold the robot).
    state = {"vx": args.vx, "vy": args.vy, "wz": args.yaw_rate, "gait": None, "changed": False}

    def key(keycode):
        step = 0.05
        moves = {265: ("vx", step), 264: ("vx", -step), 263: ("vy", step), 262: ("vy", -step),
                 ord(","): ("wz", 0.1), ord("."): ("wz", -0.1)}
        if keycode in moves:
            name, delta = moves[keycode]
            state[name] += delta
        elif keycode == ord(" "):
            state.update(vx=0.0, vy=0.0, wz=0.0)
        elif keycode in (ord("T"), ord("t")):
            state["gait"] = "trot"
        elif keycode in (ord("C"), ord("c")):
            state["gait"] = "crawl"
        state["changed"] = True

    with mujoco.viewer.launch_passive(sim.model, sim.data, key_callback=key) as v:
        wall0 = time.perf_counter()

        def sync(s, k):
            if state["changed"]:
                state["changed"] = False
                s.ctrl.set_command(command(state["vx"], state["vy"], state["wz"]))
                if state["gait"]:
                    s.ctrl.set_gait(state["gait"])
                    state["gait"] = None
            if k % 16 == 0:
                v.sync()
                lag = k * s.dt - (time.perf_counter() - wall0)
                if lag > 0:
                    time.sleep(lag)
            if not v.is_running():
                raise KeyboardInterrupt

        try:
            sim.run(args.duration, schedule, walk_start=args.walk_start, log=False, viewer=sync)
        except KeyboardInterrupt:
            pass
    return 0


def _demo(args) -> int:
    ns = argparse.Namespace(robot=args.robot, stack="S1", backend="activeset", seed=0, noise="none",
                            start="lying", gait="trot", vx=0.3, vy=0.0, yaw_rate=0.0, roll=0.0, pitch=0.0,
                            height=None, duration=args.duration, walk_start=3.0, commands=None,
                            viewer=False, quiet=False, log=args.log)
    return _run(ns)


def _scenario(args) -> int:
    from legato.metrics import table3_markdown
    from legato.scenario import available_scenarios, load_scenario, matrix_scenarios, run_scenario

    if args.list or not args.name:
        print("scenarios: " + ", ".join(available_scenarios()))
        print("matrix:    " + ", ".join(s.name for s in matrix_scenarios()))
        return 0
    sc = load_scenario(args.name)
    if args.duration:
        sc = sc.shortened(args.duration)
    if args.stack:
        sc.stack = args.stack.upper()
    print(f"scenario {sc.name}: {sc.description}", flush=True)
    m = run_scenario(sc, args.out, video=args.video)
    print(f"  distance {m['distance_m']:.2f} m, falls {m['falls']}, velocity error vx {m['velocity_error']['vx']:.3f} m/s, "
          f"controller {m['controller_us']['median']:.1f} us median, real-time factor {m['real_time_factor']:.1f}")
    if sc.table3:
        print(table3_markdown(m))
    print(f"  run directory: {m['run_dir']}")
    return 1 if m["falls"] else 0


def _scenarios(args) -> int:
    from legato.scenario import available_scenarios, load_scenario, matrix_scenarios, results_markdown, run_many

    scenarios = []
    if args.only in ("all", "named"):
        scenarios += [load_scenario(n) for n in available_scenarios()]
    if args.only in ("all", "matrix"):
        scenarios += matrix_scenarios()
    if args.duration:
        scenarios = [s.shortened(args.duration) for s in scenarios]
    t0 = time.perf_counter()
    results = run_many(scenarios, args.out, workers=args.workers, video=args.video)
    wall = time.perf_counter() - t0
    table = results_markdown(results)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.md").write_text(table + "\n")
    (out / "results.json").write_text(json.dumps({"wall_s": wall, "workers": args.workers, "results": results}, indent=2))
    print(table)
    print(f"{len(results)} scenarios in {wall:.1f} s; results in {out / 'results.md'} and {out / 'results.json'}")
    return 1 if any("error" in r for r in results) else 0


def _bench(args) -> int:
    if args.what == "wbc":
        from legato.bench import bench_wbc, print_bench

        for backend in args.backend:
            print_bench(bench_wbc(args.states, robot=args.robot, backend=backend))
        return 0
    from legato.bench import bench_loop

    bench_loop(robot=args.robot, duration=args.duration, stacks=args.stacks, repeats=args.repeats)
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="legato", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("demo", help="HyQ stands up and trots at 0.3 m/s in MuJoCo; writes the log and summary")
    d.add_argument("--robot", default="hyq")
    d.add_argument("--duration", type=float, default=10.0)
    d.add_argument("--log", default="runs/demo.npz")
    d.set_defaults(func=_demo)
    r = sub.add_parser("run", help="closed-loop simulation: stand up, then walk on command")
    r.add_argument("--robot", default="hyq", help="hyq, anymal_c or a profile .toml")
    r.add_argument("--stack", default="S1", choices=["S1", "S3", "s1", "s3"])
    r.add_argument("--backend", default="activeset")
    r.add_argument("--gait", default="trot")
    r.add_argument("--vx", type=float, default=0.0, help="forward velocity [m/s]")
    r.add_argument("--vy", type=float, default=0.0, help="lateral velocity [m/s]")
    r.add_argument("--yaw-rate", type=float, default=0.0, help="[rad/s]")
    r.add_argument("--roll", type=float, default=0.0, help="base roll offset [rad]")
    r.add_argument("--pitch", type=float, default=0.0, help="base pitch offset [rad]")
    r.add_argument("--height", type=float, default=None, help="base height [m] (default: the profile's)")
    r.add_argument("--duration", type=float, default=20.0, help="walking time [s], after the stand-up")
    r.add_argument("--walk-start", type=float, default=3.0, help="when walking starts [s] (stand-up before)")
    r.add_argument("--commands", help="command sequence file (.toml or .json; times after the walk start)")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--noise", default="none", help="sensor noise: none or realistic")
    r.add_argument("--start", default="lying", choices=["lying", "drop"])
    r.add_argument("--log", help="log path: .npz (default runs/ROBOT_STACK_TIME.npz) or a folder for CSV")
    r.add_argument("--viewer", action="store_true", help="MuJoCo's interactive viewer (needs a display)")
    r.add_argument("--quiet", action="store_true")
    r.set_defaults(func=_run)
    sc = sub.add_parser("scenario", help="run one scenario (the paper's experiments as data)")
    sc.add_argument("name", nargs="?", help="a scenario name, matrix/ROBOT-TERRAIN-STACK, or a .toml path")
    sc.add_argument("--list", action="store_true")
    sc.add_argument("--out", default="runs/scenarios")
    sc.add_argument("--video", action="store_true", help="MP4 from MuJoCo's offscreen renderer")
    sc.add_argument("--duration", type=float, help="shorten to this walking time [s]")
    sc.add_argument("--stack", choices=["S1", "S3", "s1", "s3"])
    sc.set_defaults(func=_scenario)
    ss = sub.add_parser("scenarios", help="every scenario and the terrain matrix in parallel; results table")
    ss.add_argument("--workers", type=int, default=None, help="worker processes (default: all cores)")
    ss.add_argument("--out", default="runs/scenarios")
    ss.add_argument("--only", choices=["all", "named", "matrix"], default="all")
    ss.add_argument("--duration", type=float, help="shorten every scenario to this walking time [s]")
    ss.add_argument("--video", action="store_true")
    ss.set_defaults(func=_scenarios)
    w = sub.add_parser("wbc-demo", help="HyQ standing: one WBC solve per stack")
    w.add_argument("--robot", default="hyq")
    w.set_defaults(func=_wbc_demo)
    b = sub.add_parser("bench", help="benchmarks: wbc (one tick, random states) or loop (closed-loop real-time factor)")
    b.add_argument("what", choices=["wbc", "loop"])
    b.add_argument("--states", type=int, default=3000)
    b.add_argument("--robot", default="hyq")
    b.add_argument("--backend", nargs="+", default=["activeset"],
                   help="QP back-ends to time, one after the other in this run (e.g. activeset proxqp)")
    b.add_argument("--duration", type=float, default=20.0, help="loop: walking time per run [s]")
    b.add_argument("--stacks", nargs="+", default=["S1", "S3"])
    b.add_argument("--repeats", type=int, default=3)
    b.set_defaults(func=_bench)
    args = p.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
