"""Slopes up and down with terrain estimation, on noise seeds no scenario file uses, for values of
`terrain_orientation_fraction` (README, "The trunk on slopes"): a trot at 0.3 m/s for 20 s, S1
and S3, realistic sensor noise, MuJoCo's ground truth. Prints each run (fell, the base's final x;
the ramp's toe is at x = 1 m) and the falls per fraction.

    python benchmarks/slope_sweep.py [--robots hyq] [--fractions 1.0 0.25] [--angles 10 15 20 -15 -20]
                                     [--seeds 41 42 43] [--workers 2]
"""
from __future__ import annotations

import argparse
import collections
import warnings
from concurrent.futures import ProcessPoolExecutor


def run(job) -> tuple:
    robot, stack, angle, fraction, seed = job
    warnings.simplefilter("ignore")
    from legato.locomotion import make_locomotion
    from legato.sim.runner import CommandPoint, CommandSchedule, SensorNoise, Simulation
    from legato.sim.terrain import Terrain

    ctrl = make_locomotion(robot, stack=stack, terrain_orientation_fraction=fraction)
    ctrl.set_parameters(terrain_estimation=True)
    sim = Simulation(robot, ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model),
                     terrain=Terrain("slope", {"angle": angle}))
    log = sim.run(20.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]))
    return robot, stack, angle, fraction, seed, bool(log.summary["fell"]), float(log.column("qpos", "base_x")[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", nargs="+", default=["hyq"])
    ap.add_argument("--fractions", nargs="+", type=float, default=[1.0, 0.25])
    ap.add_argument("--angles", nargs="+", type=float, default=[10.0, 15.0, 20.0, -15.0, -20.0])
    ap.add_argument("--seeds", nargs="+", type=int, default=[41, 42, 43])
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    jobs = [(r, st, a, f, sd) for r in args.robots for st in ("S1", "S3") for a in args.angles
            for f in args.fractions for sd in args.seeds]
    falls, total = collections.Counter(), collections.Counter()
    with ProcessPoolExecutor(args.workers) as ex:
        for robot, stack, angle, fraction, seed, fell, x in ex.map(run, jobs):
            print(f"{robot:9s} {stack} {angle:+5.1f} deg  fraction {fraction:.2f}  seed {seed}  "
                  f"{'FELL' if fell else 'ok  '}  final x {x:.2f} m", flush=True)
            falls[robot, fraction] += fell
            total[robot, fraction] += 1
    for (robot, fraction), n in sorted(total.items()):
        print(f"{robot}: fraction {fraction:.2f}: {falls[robot, fraction]} of {n} runs fell")


if __name__ == "__main__":
    main()
