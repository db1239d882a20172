"""`legato run` and `legato demo`: a closed-loop simulation, headless or in MuJoCo's viewer."""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

#: The motion options of `legato run`, which --commands replaces (they may not be combined).
MOTION_OPTIONS = ("gait", "vx", "vy", "yaw_rate", "roll", "pitch", "height")


def noise_model(name: str, model=None):
    from legato.errors import InvalidParameterError
    from legato.sim.runner import SensorNoise

    if name == "none":
        return SensorNoise()
    if name == "realistic":
        return SensorNoise.realistic(model)
    raise InvalidParameterError(f"noise must be 'none' or 'realistic', got {name!r}")


def check_writable(out: Path) -> None:
    """The log's place can be written, before a run of minutes finds out that it cannot."""
    from legato.errors import InvalidParameterError

    folder = out if out.suffix == "" else out.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".legato-write-test-{os.getpid()}"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise InvalidParameterError(f"cannot write the log to {str(out)!r}: {exc.strerror or exc}") from None


def _clamp_line(ticks: dict) -> str:
    parts = []
    if ticks.get("twist"):
        parts.append(f"twist scaled to the legs' reach or the gait's max_speed on {ticks['twist']} ticks")
    if ticks.get("height"):
        parts.append(f"height clamped to its range on {ticks['height']} ticks")
    if ticks.get("tilt"):
        parts.append(f"roll or pitch clamped to the tilt envelope on {ticks['tilt']} ticks")
    return "WARNING: outside the envelope, " + "; ".join(parts) if parts else "inside the envelope"


def print_summary(log, out=None) -> None:
    out = out or sys.stdout
    s = log.summary
    mv, mc = s["mean_velocity"], s["mean_command"]
    fall = f"YES at {s['fall_time_s']:.2f} s" if s["fell"] else "none"
    lines = [
        f"== {log.robot}, stack {log.stack}: {s['duration_walking_s']:.1f} s walking"
        + (f"  -- RUN FAILED: {s['failure']}" if s.get("failed") else ""),
        f"  distance           {s['distance_m']:.2f} m  (displacement x {s['displacement_xy_m'][0]:+.2f}, y {s['displacement_xy_m'][1]:+.2f} m)",
        f"  mean velocity      vx {mv['vx']:+.3f} m/s  vy {mv['vy']:+.3f} m/s  yaw rate {mv['yaw_rate']:+.3f} rad/s",
        f"  mean command       vx {mc['vx']:+.3f} m/s  vy {mc['vy']:+.3f} m/s  yaw rate {mc['yaw_rate']:+.3f} rad/s",
        f"  roll error         mean |e| {s['roll_error_rad']['mean_abs']:.4f} rad, max {s['roll_error_rad']['max_abs']:.4f} rad",
        f"  pitch error        mean |e| {s['pitch_error_rad']['mean_abs']:.4f} rad, max {s['pitch_error_rad']['max_abs']:.4f} rad",
        f"  height error       mean {s['height_error_m']['mean']:+.4f} m, max |e| {s['height_error_m']['max_abs']:.4f} m",
        f"  falls              {fall} (non-foot contact ticks {s['non_foot_contact_ticks']})",
        "  safety             " + (f"{s['safe_mode']} from {s['safe_mode_time_s']:.2f} s ({s['safe_mode_reason']})"
                                     if s.get("safe_mode") else "no safe mode")
        + (f"; {s['sensor_readings_replaced']} sensor readings replaced" if s.get("sensor_readings_replaced") else ""),
        f"  touch-downs        {s['touchdowns']} ({s['late_touchdowns']} ended by the timeout)",
        "  commands           " + _clamp_line(s.get("command_clamped_ticks", {})),
        f"  controller / tick  median {s['controller_us']['median']:.1f} us, p99 {s['controller_us']['p99']:.1f} us, max {s['controller_us']['max']:.0f} us",
        f"  WBC                {s['wbc_degraded_ticks']} degraded, {s['wbc_failed_ticks']} failed ticks; {s['saturated_ticks']} ticks with a torque clipped, "
        f"{s['torque_limits_engaged_ticks']} with the limits in the QP",
        "  end stops          " + _end_stop_line(s.get("end_stop_ticks")),
        f"  wall time          {s['wall_s']:.1f} s (real-time factor {s['real_time_factor']:.1f})",
    ]
    print("\n".join(lines), file=out)


def _end_stop_line(e) -> str:
    from legato.eval.summary import END_STOP_RAD

    if not e:
        return "-"
    if not e["ticks"]:
        return f"no joint within {END_STOP_RAD:g} rad of a limit"
    return f"{e['ticks']} ticks ({100 * e['fraction']:.1f} %) with a joint within {END_STOP_RAD:g} rad of a limit"


def print_model_repairs(sim_model, out=None) -> None:
    """What the MuJoCo model builder changed from the URDF (urdf_to_mjspec.py says why)."""
    out = out or sys.stdout
    parts = []
    if sim_model.replaced_meshes:
        parts.append(f"{len(sim_model.replaced_meshes)} collision meshes replaced by primitives")
    if sim_model.dropped_inertials:
        parts.append(f"inertials dropped (under 1e-4 kg): {', '.join(sim_model.dropped_inertials)}")
    if sim_model.repaired_inertials:
        parts.append(f"inertia tensors repaired: {', '.join(sim_model.repaired_inertials)}")
    print("  model repairs      " + ("; ".join(parts) if parts else "none"), file=out, flush=True)


def run_command(args) -> int:
    from legato.errors import InvalidParameterError
    from legato.locomotion import make_locomotion
    from legato.sim.runner import CommandPoint, CommandSchedule, Simulation, load_commands

    given = [f"--{name.replace('_', '-')}" for name in MOTION_OPTIONS if getattr(args, name) is not None]
    if args.commands:
        if given:
            raise InvalidParameterError(f"{', '.join(given)} cannot be combined with --commands (the command file "
                                        "sets the motion)")
        schedule = load_commands(args.commands)
    else:
        values = {name: getattr(args, name) for name in MOTION_OPTIONS}
        values["gait"] = values["gait"] or "trot"
        schedule = CommandSchedule([CommandPoint(t=0.0, walk=True, **{k: v for k, v in values.items() if v is not None})])
    web = getattr(args, "web", False)
    if web and args.viewer:
        raise InvalidParameterError("--viewer and --web cannot be combined (one view at a time)")
    if web and args.commands:
        raise InvalidParameterError("--web takes its commands from the page; --commands cannot be combined with it")
    if web and args.log:
        raise InvalidParameterError("--web runs without a log (a live session has no planned length); drop --log")
    if args.duration is None:
        args.duration = 3600.0 if web else 20.0
    from legato.sim.overlays import parse_overlays

    parse_overlays(getattr(args, "overlays", "all"))  # checked before anything runs
    out = Path(args.log) if args.log else Path("runs") / f"{args.robot}_{args.stack}_{int(time.time())}.npz"
    if not (args.viewer or web):
        check_writable(out)
    if args.viewer:
        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            print("legato run --viewer: no display (DISPLAY and WAYLAND_DISPLAY are unset); "
                  "run headless without --viewer", file=sys.stderr)
            return 2
    from legato.cli import overrides

    settings = overrides(args.robot, getattr(args, "settings", None))
    controller = make_locomotion(args.robot, stack=args.stack, backend=args.backend, friction=getattr(args, "mu", None),
                                 **settings)
    from legato.sim.plant import PlantOptions

    plant = PlantOptions(friction=getattr(args, "friction", None), actuation_delay=getattr(args, "delay", 0.0),
                         payload_kg=getattr(args, "payload", 0.0))
    sim = Simulation(args.robot, controller, seed=args.seed, noise=noise_model(args.noise, controller.model), start=args.start,
                     plant=plant)
    quiet = args.quiet

    def progress(t, total):
        if not quiet and t > 0 and abs(t - round(t)) < 1e-9 and int(round(t)) % 5 == 0:
            x, y, z = sim.data.qpos[:3]
            print(f"  t {t:5.1f} / {total:.1f} s   base x {x:+6.2f} y {y:+6.2f} z {z:5.3f} m   "
                  f"mode {sim.ctrl.mode.name.lower()}", flush=True)

    if args.viewer:
        return _run_viewer(sim, schedule, args)
    if web:
        return _run_web(sim, args)
    if not quiet:
        conditions = "".join([f", friction {plant.friction:g}" if plant.friction else "",
                              f", controller friction {args.mu:g}" if getattr(args, "mu", None) else "",
                              f", actuation delay {1000 * plant.actuation_delay:g} ms" if plant.actuation_delay else "",
                              f", payload {plant.payload_kg:g} kg" if plant.payload_kg else "",
                              "".join(f", {k} = {v}" for k, v in settings.items())])
        print(f"legato run: {sim.robot}, stack {sim.stack}, {args.duration:.1f} s walking after a "
              f"{args.walk_start:.1f} s stand-up, seed {args.seed}{conditions}", flush=True)
        print_model_repairs(sim.plant.sim)
    log = sim.run(args.duration, schedule, walk_start=args.walk_start, progress=progress)
    print_summary(log)
    path = log.save(out)
    if out.suffix == ".npz":
        out.with_suffix(".json").write_text(json.dumps(log.summary, indent=2))
    print(f"  log                {path}  (format: README, 'Run logs')")
    return exit_status(log.summary)


def exit_status(summary: dict) -> int:
    """1 when the run fell, failed (MuJoCo) or the supervisor sent the controller to a safe mode."""
    from legato.eval.summary import run_failed

    return 1 if run_failed(summary) else 0


def _run_viewer(sim, schedule, args) -> int:  # pragma: no cover - needs a display
    """Interactive: MuJoCo's viewer, real time; arrows set vx / vy, ',' '.' the yaw rate,
    space stops, 't' / 'c' trot / crawl, 'd' damping, 'p' passive, 'u' stand up (also out of a
    safe mode, once the robot is upright or lying still)."""
    import mujoco.viewer

    from legato.locomotion import envelope
    from legato.sim.teleop import Teleop

    # The key callback runs on the viewer's thread and only edits the Teleop; the simulation
    # loop applies it (the viewer keeps its callback until exit: it must not hold the robot).
    teleop = Teleop(envelope(sim.profile), gait=args.gait or "trot")
    teleop.set(vx=args.vx or 0.0, vy=args.vy or 0.0, yaw_rate=args.yaw_rate or 0.0)
    gaits = teleop.envelope["gaits"]

    def key(keycode):
        moves = {265: "forward", 264: "back", 263: "left", 262: "right", ord(","): "turn left", ord("."): "turn right"}
        actions = {ord("D"): "damp", ord("P"): "passive", ord("U"): "stand_up"}
        c = ord(chr(keycode).upper()) if 0 < keycode < 256 else keycode
        if keycode in moves:
            teleop.nudge(**Teleop.STEPS[moves[keycode]])
        elif keycode == ord(" "):
            teleop.stop()
        elif c == ord("T") and "trot" in gaits:
            teleop.set_gait("trot")
        elif c == ord("C") and "crawl" in gaits:
            teleop.set_gait("crawl")
        elif c in actions:
            teleop.request(actions[c])

    with mujoco.viewer.launch_passive(sim.model, sim.data, key_callback=key) as v:
        wall0 = time.perf_counter()

        from legato.sim.overlays import LiveOverlays, draw_mjv, parse_overlays

        overlays = parse_overlays(getattr(args, "overlays", "all"))
        live = LiveOverlays(sim) if overlays else None

        def sync(s, k):
            teleop.apply(s.ctrl)
            if live is not None:
                live.track(k, overlays)
            if k % 16 == 0:
                if live is not None:
                    with v.lock():
                        v.user_scn.ngeom = 0
                        draw_mjv(v.user_scn, live.shapes(k, overlays))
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


def _run_web(sim, args) -> int:
    """`legato run --web`: the simulation at real time (times --rate), viewed and driven from a browser."""
    from legato.sim.web import WebRun

    initial = {"gait": args.gait, "vx": args.vx, "vy": args.vy, "yaw_rate": args.yaw_rate, "roll": args.roll,
               "pitch": args.pitch, "height": args.height}
    from legato.sim.overlays import parse_overlays

    view = WebRun(sim, host=args.host, port=args.port, rate=args.rate, initial=initial,
                  overlays=parse_overlays(getattr(args, "overlays", "all")))
    print(f"legato run --web: {sim.robot}, stack {sim.stack}, seed {args.seed}: open {view.url} "
          f"(Ctrl-C stops; {args.duration:g} s of walking at most)", flush=True)
    t = view.run(args.duration, walk_start=args.walk_start)
    print(f"legato run --web: stopped at t {t:.1f} s, mode {sim.ctrl.mode.name.lower()}", flush=True)
    return 0


def demo_command(args) -> int:
    ns = argparse.Namespace(robot=args.robot, stack="S1", backend="activeset", seed=0, noise="none",
                            start="lying", gait="trot", vx=0.3, vy=None, yaw_rate=None, roll=None, pitch=None,
                            height=None, duration=args.duration, walk_start=3.0, commands=None,
                            viewer=False, quiet=False, log=args.log)
    return run_command(ns)
