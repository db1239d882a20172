"""Every quadruped of example-robot-data, from its URDF alone: `legato robot init` (no edit),
then `legato run` from lying down, 10 s of trot and crawl on both stacks, at speeds proportional to
size (ANYmal C's 0.5 and 0.15 m/s x sqrt(leg length ratio), Froude), and the trot at the top of
the generated envelope ("top": ANYmal C's 0.8 m/s x sqrt(s), the speed-adapted cycle). Prints one line per run
(MuJoCo's ground truth) and the count of falls; the README's "Any quadruped" table.

    python benchmarks/robots_from_urdf.py [ROBOTS|all] [--workers 2] [--out DIR] [--no-srdf]
"""
from __future__ import annotations

import argparse
import itertools
import json
import subprocess
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from legato.robots import robots_dir

CASES = {
    "hyq_generated": ("hyq_description/robots/hyq_no_sensors.urdf", "hyq_description/srdf/hyq.srdf"),
    "anymal_c_generated": ("anymal_c_simple_description/urdf/anymal.urdf", None),
    "anymal_b": ("anymal_b_simple_description/robots/anymal.urdf", "anymal_b_simple_description/srdf/anymal.srdf"),
    "b1": ("b1_description/urdf/b1.urdf", "b1_description/srdf/b1.srdf"),
    "laikago": ("laikago_description/urdf/laikago.urdf", None),
    "go1": ("go1_description/urdf/go1.urdf", "go1_description/srdf/go1.srdf"),
    "go2": ("go2_description/urdf/go2.urdf", "go2_description/srdf/go2.srdf"),
    "a1": ("a1_description/urdf/a1.urdf", "a1_description/srdf/a1.srdf"),
    "solo12": ("solo_description/robots/solo12.urdf", "solo_description/srdf/solo.srdf"),
}


def init(name: str, out: Path, use_srdf: bool = True) -> float:
    from legato.robots.generate import generate_profile
    from legato.robots.geometry import Quadruped

    urdf, srdf = CASES[name]
    R = robots_dir()
    gen = generate_profile(R / urdf, R / srdf if srdf and use_srdf else None, name=name, profile_dir=out)
    (out / f"{name}.toml").write_text(gen.to_toml())
    ref = Quadruped(*_ref())
    return Quadruped(R / urdf, gen.value("", "feet")).leg_length / ref.leg_length


def _ref():
    from legato.robots import load_profile
    p = load_profile("anymal_c")
    return p.urdf, p.feet


def run(job) -> str:
    name, stack, kind, s, out = job
    v = {"trot": 0.5, "crawl": 0.15, "top": 0.8}[kind] * s ** 0.5
    gait = "crawl" if kind == "crawl" else "trot"
    log = out / f"{name}_{stack}_{kind}.npz"
    cmd = ["legato", "run", "--robot", str(out / f"{name}.toml"), "--stack", stack, "--gait", gait,
           "--vx", f"{v:.3f}", "--duration", "10", "--log", str(log), "--quiet"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    try:
        sm = json.loads(log.with_suffix(".json").read_text())
    except OSError:
        return f"{name:19s} {stack} {kind:5s} vx {v:.2f}: no summary (exit {r.returncode}) {r.stderr[-200:]}"
    bad = sm["fell"] or sm.get("failed") or sm.get("safe_mode") or not sm["stood_up"]
    return (f"{name:19s} {stack} {kind:5s} vx cmd {v:.2f} measured {sm['mean_velocity']['vx']:+.3f} m/s  "
            f"{'FELL' if bad else 'ok'}  stood_up {sm['stood_up']}  safe_mode {sm.get('safe_mode')}  "
            f"late touch-downs {sm['late_touchdowns']}/{sm['touchdowns']}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("robots", nargs="?", default="all")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=None)
    ap.add_argument("--no-srdf", action="store_true", help="generate from the URDFs alone")
    args = ap.parse_args()
    names = list(CASES) if args.robots == "all" else args.robots.split(",")
    out = Path(args.out or tempfile.mkdtemp(prefix="legato-robots-"))
    out.mkdir(parents=True, exist_ok=True)
    scale = {n: init(n, out, not args.no_srdf) for n in names}
    jobs = [(n, st, g, scale[n], out) for n, st, g in itertools.product(names, ["S1", "S3"], ["trot", "crawl", "top"])]
    falls = 0
    with ProcessPoolExecutor(args.workers) as ex:
        for line in ex.map(run, jobs):
            falls += "FELL" in line or "no summary" in line
            print(line, flush=True)
    print(f"{falls} of {len(jobs)} runs fell (profiles and logs in {out})")
    return 1 if falls else 0


if __name__ == "__main__":
    sys.exit(main())
