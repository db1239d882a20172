"""The command envelope's edges (README, "The command envelope"): does anything inside it, or
clamped onto its boundary, fall? Flat ground, seed 0, MuJoCo's ground truth. Four sets of runs:

* edges: commands at 3 x the boundary (so scaled onto it) in 9 directions, 8 s;
* corners: diagonal trots at 0.35 and 0.5 m/s turning at +-0.5 rad/s, 10 s (HyQ, ANYmal);
* heights: 0.75 and 1.08 of the nominal height, trot 0.3 m/s, 10 s;
* tilt: roll, pitch or both at the tilt envelope (0.15 rad), trotting 0.3 m/s and standing, S1.

    python benchmarks/envelope_edges.py [--robots hyq,anymal_c,go1,solo12] [--workers 2]
"""
from __future__ import annotations

import argparse
import itertools
import sys
import warnings
from concurrent.futures import ProcessPoolExecutor

DIRECTIONS = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0.7, 0.7, 0), (0, 0, 1), (1, 0, 1), (1, 0, -1),
              (0.7, -0.7, 1), (-0.7, 0.7, -1)]


def run(job) -> tuple:
    kind, robot, stack, cmd = job
    warnings.simplefilter("ignore")
    from legato.sim.runner import CommandPoint, CommandSchedule, Simulation

    sim = Simulation(robot, stack=stack)
    point = dict(cmd)
    if "height_fraction" in point:
        point["height"] = point.pop("height_fraction") * sim.ctrl.parameters.nominal_height
    duration = 8.0 if kind == "edges" else 10.0
    log = sim.run(duration, CommandSchedule([CommandPoint(t=0.0, gait="trot", **point)]))
    s = log.summary
    return kind, robot, stack, cmd, bool(s["fell"] or s.get("failed")), s["safe_mode_reason"]


def jobs(robots: list[str]) -> list:
    out = []
    for r, st, d in itertools.product(robots, ("S1", "S3"), DIRECTIONS):
        out.append(("edges", r, st, {"walk": True, "vx": 3.0 * d[0], "vy": 3.0 * d[1], "yaw_rate": 3.0 * d[2]}))
    for r in [x for x in robots if x in ("hyq", "anymal_c")]:
        for st, (sx, sy), v, w in itertools.product(("S1", "S3"), ((-1, 1), (-1, -1), (1, 1), (1, -1)), (0.35, 0.5),
                                                    (-0.5, 0.5)):
            out.append(("corners", r, st, {"walk": True, "vx": v * sx / 2 ** 0.5, "vy": v * sy / 2 ** 0.5,
                                           "yaw_rate": w}))
        for (roll, pitch), walk in itertools.product(((0.15, 0.0), (0.0, 0.15), (-0.15, -0.15)), (True, False)):
            out.append(("tilt", r, "S1", {"walk": walk, "vx": 0.3 if walk else 0.0, "roll": roll, "pitch": pitch}))
    for r, st, f in itertools.product(robots, ("S1", "S3"), (0.75, 1.08)):
        out.append(("heights", r, st, {"walk": True, "vx": 0.3, "height_fraction": f}))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", default="hyq,anymal_c,go1,solo12")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    todo = jobs(args.robots.split(","))
    falls: dict[str, list[int]] = {}
    with ProcessPoolExecutor(args.workers) as ex:
        for kind, robot, stack, cmd, fell, reason in ex.map(run, todo):
            falls.setdefault(kind, [0, 0])
            falls[kind][0] += fell
            falls[kind][1] += 1
            if fell:
                print(f"FELL {kind} {robot} {stack} {cmd} ({reason})", flush=True)
    for kind, (n_fell, n) in falls.items():
        print(f"{kind:8s} {n_fell} of {n} runs fell")
    return 1 if any(f for f, _ in falls.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
