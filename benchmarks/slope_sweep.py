"""Slopes up and down with terrain estimation, on noise seeds no scenario file uses: a trot at
0.3 m/s for 20 s, S1 and S3, realistic sensor noise, MuJoCo's ground truth. Prints each run (fell,
the base's final x; the ramp's toe is at x = 1 m, a downhill's bottom at 1 + 4 cos(angle)) and the
falls per robot, angle and setting. `--fractions` compares values of
`terrain_orientation_fraction` (README, "The trunk on slopes"; default: the profile's), `--set
KEY=VALUE` (repeatable, as `legato run --set`) builds every controller with those parameters
(README, "The stride's end": `--set swing_stride_end=1` is the paper's swing).

    python benchmarks/slope_sweep.py [--robots hyq anymal_c] [--angles 10 15 20 -15 -20]
                                     [--seeds 41-43,47] [--fractions 1.0 0.25] [--set KEY=VALUE]
                                     [--workers 2]
"""
from __future__ import annotations

import argparse
import collections
import warnings
from concurrent.futures import ProcessPoolExecutor

from terrain_sweep import seeds_arg

from legato.cli import _setting  # --set's parser, as `legato run --set`


def run(job) -> tuple:
    robot, stack, angle, fraction, seed, overrides = job
    warnings.simplefilter("ignore")
    from legato.locomotion import make_locomotion
    from legato.sim.runner import CommandPoint, CommandSchedule, SensorNoise, Simulation
    from legato.sim.terrain import Terrain

    kwargs = dict(overrides)
    if fraction is not None:
        kwargs["terrain_orientation_fraction"] = fraction
    ctrl = make_locomotion(robot, stack=stack, **kwargs)
    ctrl.set_parameters(terrain_estimation=True)
    sim = Simulation(robot, ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model),
                     terrain=Terrain("slope", {"angle": angle}))
    log = sim.run(20.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]))
    return (robot, stack, angle, ctrl.parameters.terrain_orientation_fraction, seed, bool(log.summary["fell"]),
            float(log.column("qpos", "base_x")[-1]))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", nargs="+", default=["hyq"])
    ap.add_argument("--fractions", nargs="+", type=float, default=[None])
    ap.add_argument("--angles", nargs="+", type=float, default=[10.0, 15.0, 20.0, -15.0, -20.0])
    ap.add_argument("--seeds", type=seeds_arg, default=[41, 42, 43], help="e.g. 47-58,70")
    ap.add_argument("--set", action="append", default=[], type=_setting, metavar="KEY=VALUE")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    overrides = tuple(args.set)
    jobs = [(r, st, a, f, sd, overrides) for r in args.robots for st in ("S1", "S3") for a in args.angles
            for f in args.fractions for sd in args.seeds]
    falls, total = collections.Counter(), collections.Counter()
    with ProcessPoolExecutor(args.workers) as ex:
        for robot, stack, angle, fraction, seed, fell, x in ex.map(run, jobs):
            print(f"{robot:9s} {stack} {angle:+5.1f} deg  fraction {fraction:.2f}  seed {seed}  "
                  f"{'FELL' if fell else 'ok  '}  final x {x:.2f} m", flush=True)
            falls[robot, angle, fraction] += fell
            total[robot, angle, fraction] += 1
    setting = f" (with {dict(overrides)})" if overrides else ""
    for (robot, angle, fraction), n in sorted(total.items()):
        print(f"{robot}: {angle:+.0f} deg, fraction {fraction:.2f}: {falls[robot, angle, fraction]} of {n} runs fell")
    print(f"all: {sum(falls.values())} of {sum(total.values())} runs fell{setting}")


if __name__ == "__main__":
    main()
