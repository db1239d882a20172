"""The `legato` command.

    legato demo                      HyQ stands up and trots 10 s in MuJoCo; writes log + summary
    legato run --robot hyq --gait trot --vx 0.3 --duration 20 [--viewer | --web] [--commands FILE]
    legato scenario NAME [--video]   one scenario: log, metrics, plots (and video) in runs/scenarios/
    legato scenarios [--workers N] [--ray WHERE]   every scenario and the terrain matrix, in parallel
                                     (processes, or tasks of a Ray cluster); results table
    legato robustness [--robot R] [--stack S] [--ray WHERE] [--set K=V]   the robustness battery
    legato replay RUN [RUN2 ...] [--video OUT.mp4 | --viewer | --web]   saved runs rendered (side by side)
    legato robot init URDF [--srdf SRDF] -o PROFILE.toml    a profile generated from a URDF
    legato robot check PROFILE.toml  the profile's schema and physical checks
    legato wbc-demo                  one whole-body solve per stack on HyQ standing
    legato bench wbc|loop [--compare] benchmarks (medians and percentiles)
    legato cmake-prefix              CMAKE_PREFIX_PATH for a C++ program using this installation
"""
from __future__ import annotations

import argparse
import math
import sys

from legato.cli import replay as replay_cli
from legato.cli import robot as robot_cli
from legato.cli import robustness as robustness_cli
from legato.cli import run as run_cli
from legato.cli import scenarios as scenarios_cli
from legato.cli import tools
from legato.cli.run import print_summary  # noqa: F401  (part of the CLI's API)


class _Parser(argparse.ArgumentParser):
    """Bad input is one line on stderr, exit status 2 (argparse's usage stays on --help)."""

    def error(self, message):
        self.exit(2, f"legato: error: {message}\n")


def _number_type(what: str, low: float | None = None, strict: bool = False, high: float = math.inf):
    """An argparse type: a finite number (of `what`) within the bounds, else argparse's error."""
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        ok = math.isfinite(value) and (low is None or (value > low if strict else value >= low)) and value <= high
        if not ok:
            bound = "" if low is None else f" {'>' if strict else '>='} {low:g}"
            limit = "" if high == math.inf else f" (at most {high:g})"
            raise argparse.ArgumentTypeError(f"expected a finite number of {what}{bound}{limit}, got {text!r}")
        return value
    return parse


_seconds = _number_type("seconds", 0.0, strict=True, high=86400.0)
_time = _number_type("seconds", 0.0, high=86400.0)
_number = _number_type("SI units")
_positive = _number_type("SI units", 0.0, strict=True)
_non_negative = _number_type("SI units", 0.0)


def _seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {text!r}")
    return value


def _setting(text: str) -> tuple:
    """--set KEY=VALUE: a LocomotionParameters field and its value (true/false, an integer or a
    number); the key and the value's type are checked against the controller when it is built."""
    key, sep, value = text.partition("=")
    key, value = key.strip(), value.strip()
    if not sep or not key or not value:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE (e.g. torque_limits=true), got {text!r}")
    low = value.lower()
    if low in ("true", "false"):
        return key, low == "true"
    try:
        return key, int(value)
    except ValueError:
        pass
    try:
        return key, float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{key}: expected true, false or a number, got {value!r}") from None


def overrides(robot: str, settings) -> dict:
    """--set's settings as make_locomotion overrides, checked on `robot`'s controller: an unknown
    key or a value of the wrong type is an error that names it."""
    from legato.errors import InvalidParameterError
    from legato.locomotion import make_locomotion

    out = dict(settings or [])
    for key, value in out.items():
        try:
            make_locomotion(robot, **{key: value})
        except TypeError:
            raise InvalidParameterError(f"--set {key}: a value of another type is expected (a number, or "
                                        f"true/false for a switch), got {value!r}") from None
    return out


def _stack(name: str) -> str:
    from legato._core import UnknownNameError, parse_stack_kind

    try:
        return parse_stack_kind(name).name
    except UnknownNameError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def main(argv=None) -> int:
    """The `legato` command; bad input is one line on stderr and exit status 2, a fall (or a
    safe mode, or a failed simulation) exit status 1."""
    from legato.errors import LegatoError

    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except LegatoError as exc:
        print(f"legato: error: {exc}", file=sys.stderr)
        return 2


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="legato", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True, parser_class=_Parser)
    d = sub.add_parser("demo", help="HyQ stands up and trots at 0.3 m/s in MuJoCo; writes the log and summary")
    d.add_argument("--robot", default="hyq")
    d.add_argument("--duration", type=_seconds, default=10.0)
    d.add_argument("--log", default="runs/demo.npz")
    d.set_defaults(func=run_cli.demo_command)
    r = sub.add_parser("run", help="closed-loop simulation: stand up, then walk on command")
    r.add_argument("--robot", default="hyq", help="hyq, anymal_c, go1, solo12 or a profile .toml (legato robot init makes one)")
    r.add_argument("--stack", default="S1", type=_stack, help="S1 (weighted) or S3 (strict priorities)")
    r.add_argument("--backend", default="activeset")
    r.add_argument("--gait", default=None, help="trot (default) or crawl, or a gait of the profile")
    r.add_argument("--vx", type=_number, default=None, help="forward velocity [m/s] (default 0)")
    r.add_argument("--vy", type=_number, default=None, help="lateral velocity [m/s] (default 0)")
    r.add_argument("--yaw-rate", type=_number, default=None, help="[rad/s] (default 0)")
    r.add_argument("--roll", type=_number, default=None, help="base roll offset [rad] (default 0)")
    r.add_argument("--pitch", type=_number, default=None, help="base pitch offset [rad] (default 0)")
    r.add_argument("--height", type=_number, default=None, help="base height [m] (default: the profile's)")
    r.add_argument("--duration", type=_seconds, default=None,
                   help="walking time [s], after the stand-up (default 20; with --web 3600)")
    r.add_argument("--walk-start", type=_time, default=3.0,
                   help="when walking starts [s] (stand-up before)")
    r.add_argument("--commands", help="command sequence file (.toml or .json; times after the walk start); "
                   "not combined with --gait, --vx, ...")
    r.add_argument("--seed", type=_seed, default=0)
    r.add_argument("--noise", default="none", choices=["none", "realistic"], help="sensor noise")
    r.add_argument("--start", default="lying", choices=["lying", "drop"])
    r.add_argument("--friction", type=_positive, default=None, help="ground friction coefficient (default 0.8)")
    r.add_argument("--mu", type=_positive, default=None,
                   help="the controller's friction coefficient (default the profile's, 0.8): the floor's, or lower")
    r.add_argument("--delay", type=_time, default=0.0, help="actuation delay [s], unknown to the controller")
    r.add_argument("--payload", type=_non_negative, default=0.0, help="mass on the trunk [kg], unknown to the controller")
    r.add_argument("--log", help="log path: .npz (default runs/ROBOT_STACK_TIME.npz) or a folder for CSV")
    r.add_argument("--viewer", action="store_true", help="MuJoCo's interactive viewer (needs a display)")
    r.add_argument("--web", action="store_true",
                   help="a live view with teleop in the browser (viser: pip install 'legato[web]'); no display needed")
    r.add_argument("--host", default="127.0.0.1",
                   help="--web: the address to listen on (default 127.0.0.1, this machine only; 0.0.0.0: every "
                        "network, with no authentication)")
    r.add_argument("--port", type=int, default=8080, help="--web: the port (default 8080)")
    r.add_argument("--rate", type=_positive, default=1.0, help="--web: simulated seconds per wall second (default 1)")
    r.add_argument("--set", dest="settings", type=_setting, action="append", metavar="KEY=VALUE",
                   help="a controller parameter (LocomotionParameters), e.g. --set torque_limits=true; repeatable")
    r.add_argument("--overlays", default="all",
                   help="--viewer, --web: overlays to draw, comma-separated (forces, estimates, support, footholds, "
                        "swing, command; all, the default; none)")
    r.add_argument("--quiet", action="store_true")
    r.set_defaults(func=run_cli.run_command)
    sc = sub.add_parser("scenario", help="run one scenario (the paper's experiments as data)")
    sc.add_argument("name", nargs="?", help="a scenario name, matrix/ROBOT-TERRAIN-STACK, or a .toml path")
    sc.add_argument("--list", action="store_true")
    sc.add_argument("--out", default="runs/scenarios")
    sc.add_argument("--video", action="store_true", help="MP4 from MuJoCo's offscreen renderer")
    sc.add_argument("--overlays", default="none",
                    help="--video: overlays to draw, comma-separated (forces, estimates, support, footholds, swing, "
                         "command; all; default none)")
    sc.add_argument("--duration", type=_seconds, help="shorten to this walking time [s]")
    sc.add_argument("--stack", type=_stack)
    sc.set_defaults(func=scenarios_cli.scenario_command)
    ss = sub.add_parser("scenarios", help="every scenario and the terrain matrix in parallel; results table")
    ss.add_argument("--workers", type=int, default=None, help="worker processes (default: all cores)")
    ss.add_argument("--ray", metavar="WHERE", default=None,
                    help="run each scenario as a Ray task: local (a cluster on this machine), auto (the one "
                         "`ray start` runs here) or a cluster's address; pip install 'legato[ray]'")
    ss.add_argument("--out", default="runs/scenarios")
    ss.add_argument("--only", choices=["all", "named", "matrix"], default="all")
    ss.add_argument("--duration", type=_seconds, help="shorten every scenario to this walking time [s]")
    ss.add_argument("--video", action="store_true")
    ss.set_defaults(func=scenarios_cli.scenarios_command)
    rb = sub.add_parser("robustness", help="the robustness battery: pushes, friction, delay, payload, noise, "
                        "terrain seeds, slopes, gait switches, random twists; results.md, results.json, margins.png")
    rb.add_argument("--robot", default="hyq,anymal_c", help="robots, comma-separated (default hyq,anymal_c)")
    rb.add_argument("--stack", default="S1", help="stacks, comma-separated: S1, S3 or S1,S3 (default S1)")
    rb.add_argument("--checks", default=None, help="checks, comma-separated (default all): " + ", ".join(robustness_cli.checks()))
    rb.add_argument("--quick", action="store_true", help="a short subset (CI's): fewer seeds and phases, no bisection")
    rb.add_argument("--samples", type=int, default=1, metavar="N",
                    help="each single-run check (friction, delay, payload, slope, downhill, steps) on N seeds "
                         "with realistic sensor noise: its cell a rate (default 1: one run, no noise)")
    rb.add_argument("--workers", type=int, default=None, help="worker processes (default: all cores)")
    rb.add_argument("--ray", metavar="WHERE", default=None,
                    help="run each trial as a Ray task: local, auto or a cluster's address (see `legato scenarios`)")
    rb.add_argument("--out", default="runs/robustness")
    rb.add_argument("--set", dest="settings", type=_setting, action="append", metavar="KEY=VALUE",
                    help="a controller parameter for every trial, e.g. --set torque_limits=true; repeatable")
    rb.set_defaults(func=robustness_cli.robustness_command)
    ro = sub.add_parser("robot", help="robot profiles: init (from a URDF), check")
    ro_sub = ro.add_subparsers(dest="robot_cmd", required=True, parser_class=_Parser)
    ri = ro_sub.add_parser("init", help="generate a profile from a URDF (and SRDF); every value commented")
    ri.add_argument("urdf")
    ri.add_argument("--srdf", default=None, help="the SRDF: its end effectors, leg groups and 'standing' state")
    ri.add_argument("--name", default=None, help="the robot's name (default: the URDF's file name)")
    ri.add_argument("--feet", default=None, help="the foot frames LF,RF,LH,RH (default: found in the tree)")
    ri.add_argument("-o", "--output", required=True, help="the profile to write (.toml)")
    ri.add_argument("--force", action="store_true", help="overwrite an existing file")
    ri.set_defaults(func=robot_cli.init_command)
    rc = ro_sub.add_parser("check", help="a profile's schema and physical checks (also run at every load)")
    rc.add_argument("profile", help="a robot name or a profile .toml")
    rc.set_defaults(func=robot_cli.check_command)
    rp = sub.add_parser("replay", help="render saved runs (a .npz log or a run directory), one or side by side")
    rp.add_argument("runs", nargs="+", help="run logs (.npz) or run directories holding log.npz")
    rp.add_argument("--video", metavar="OUT", help="the MP4 to write (default runs/replay.mp4)")
    rp.add_argument("--viewer", action="store_true", help="MuJoCo's viewer at real time (needs a display)")
    rp.add_argument("--web", action="store_true", help="in the browser (viser), with play, pause and a time slider")
    rp.add_argument("--host", default="127.0.0.1", help="--web: the address to listen on (default 127.0.0.1)")
    rp.add_argument("--port", type=int, default=8080, help="--web: the port (default 8080)")
    rp.add_argument("--fps", type=int, default=30)
    rp.add_argument("--start", type=float, default=0.0, help="from this time of the run [s]")
    rp.add_argument("--end", type=float, default=None, help="to this time [s] (default: the shortest run's end)")
    rp.add_argument("--speed", type=float, default=1.0, help="--viewer, --web: playback speed (1: real time)")
    rp.add_argument("--overlays", default="all",  # --video, --viewer, --web
                    help="comma-separated: forces (true contact forces), estimates (Eq. 18's), support "
                         "(polygon of the feet in contact), footholds (swing references), swing (their paths "
                         "since lift-off), command; all (default) or none")
    rp.set_defaults(func=replay_cli.replay_command)
    w = sub.add_parser("wbc-demo", help="HyQ standing: one WBC solve per stack")
    w.add_argument("--robot", default="hyq")
    w.set_defaults(func=tools.wbc_demo_command)
    b = sub.add_parser("bench", help="benchmarks: wbc (one tick, random states) or loop (closed-loop real-time factor)")
    b.add_argument("what", choices=["wbc", "loop"])
    b.add_argument("--states", type=int, default=3000)
    b.add_argument("--robot", default="hyq")
    b.add_argument("--backend", nargs="+", default=["activeset"],
                   help="QP back-ends to time, one after the other in this run (e.g. activeset proxqp)")
    b.add_argument("--duration", type=float, default=10.0,
                   help="walking time per run [s] (loop: each timed run; wbc: the warm closed-loop trot)")
    b.add_argument("--compare", action="store_true",
                   help="wbc: the same QPs (every level, cold and warm) solved by DAQP and quadprog too")
    b.add_argument("--dump", metavar="FILE", help="wbc: write those QPs for the C++ legato_bench_qp (eiquadprog)")
    b.add_argument("--bench-qp", metavar="EXE", default=None,
                   help="wbc --compare: the C++ legato_bench_qp to run on the same QPs (Legato against eiquadprog; "
                        "default: _build/cpp/legato_bench_qp when it is there)")
    b.add_argument("--placo", action="store_true",
                   help="wbc --compare: PlaCo's DynamicsSolver on the same states too (installed once in "
                        "~/.cache/legato/placo-venv)")
    b.add_argument("--stacks", nargs="+", default=["S1", "S3"])
    b.add_argument("--repeats", type=int, default=3)
    b.set_defaults(func=tools.bench_command)
    c = sub.add_parser("cmake-prefix", help="CMAKE_PREFIX_PATH for a C++ program using legato::legato_core")
    c.set_defaults(func=tools.cmake_prefix_command)
    return p


if __name__ == "__main__":
    sys.exit(main())
