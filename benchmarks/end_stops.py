"""HyQ's (or any robot's) trot on its joints' end stops (README, "The end stops"): 15 s trots at
the given speeds, realistic sensor noise, S1 and S3, two noise seeds; prints each run's fall (or safety trip),
mean speed and the fraction of walking ticks with a joint within END_STOP_RAD of its limit
(the summary's `end_stop_ticks`), with the joints most often there.

    python benchmarks/end_stops.py [--robot hyq] [--speeds 0.5,0.8,1.0] [--seeds 1,2]
                                   [--set swing_joint_margin=0.05 ...] [--workers 2]
"""
from __future__ import annotations

import argparse
import sys
import warnings
from concurrent.futures import ProcessPoolExecutor


def run(job) -> tuple:
    robot, stack, seed, vx, settings, seconds = job
    warnings.simplefilter("ignore")
    from legato.eval.summary import run_failed
    from legato.locomotion import make_locomotion
    from legato.robots import load_robot
    from legato.sim.runner import CommandPoint, CommandSchedule, SensorNoise, Simulation

    ctrl = make_locomotion(robot, stack=stack, **settings)
    sim = Simulation(robot, ctrl, seed=seed, noise=SensorNoise.realistic(load_robot(robot)[0]))
    s = sim.run(seconds, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=vx)])).summary
    e = s["end_stop_ticks"]
    top = sorted(e["by_joint"].items(), key=lambda kv: -kv[1])[:3]
    return stack, seed, vx, run_failed(s), s["mean_velocity"]["vx"], e["fraction"], top


def main() -> int:
    from legato.cli import _setting, overrides

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robot", default="hyq")
    ap.add_argument("--speeds", default="0.5,0.8,1.0")
    ap.add_argument("--seeds", default="1,2")
    ap.add_argument("--seconds", type=float, default=15.0)
    ap.add_argument("--set", dest="settings", type=_setting, action="append", metavar="KEY=VALUE",
                    help="a controller parameter, as `legato robustness --set`")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    settings = overrides(args.robot, args.settings)
    jobs = [(args.robot, st, int(sd), float(vx), settings, args.seconds) for vx in args.speeds.split(",")
            for st in ("S1", "S3") for sd in args.seeds.split(",")]
    falls = 0
    with ProcessPoolExecutor(args.workers) as ex:
        for stack, seed, vx, fell, v, fraction, top in ex.map(run, jobs):
            falls += fell
            joints = ", ".join(f"{n} {k}" for n, k in top) or "-"
            print(f"{args.robot} {stack} seed {seed} vx {vx:.2f}: {'FELL' if fell else 'walks'}, mean vx {v:.2f} m/s, "
                  f"end stops {100 * fraction:.1f} % of the walking ticks ({joints})", flush=True)
    print(f"{falls} of {len(jobs)} runs fell")
    return 1 if falls else 0


if __name__ == "__main__":
    sys.exit(main())
