"""Blind rough terrain on terrain seeds no scenario file uses: 10 cm blocks, +-8 cm heightfields
and 10 cm steps, a trot at 0.3 m/s for 15 s (steps: 30 s, terrain estimation on, and a run that
stops short of the staircase's end counts as stalled), S1 and S3, the battery's terrain settings
(`legato robustness`: step height and reach depth 1.3 x the profile's),
MuJoCo's ground truth. Prints every fall (its time, the touch-downs ended by the time-out) and the
falls per robot, stack and terrain; `--set KEY=VALUE` (repeatable) builds every controller with a
LocomotionParameters override, to compare variants on the same seeds.

    python benchmarks/terrain_sweep.py [--robots hyq anymal_c] [--terrains blocks rough]
                                       [--seeds 100-119] [--noise] [--set KEY=VALUE] [--workers 2]
"""
from __future__ import annotations

import argparse
import collections
import warnings
from concurrent.futures import ProcessPoolExecutor

from legato.cli import _setting  # --set's parser, as `legato run --set`
from legato.eval.robustness import STAIRS_DURATION, _terrain_params, _walk, crossed_staircase

TERRAINS = {"blocks": ("blocks", {"height": 0.10}, 15.0), "rough": ("rough", {"amplitude": 0.08}, 15.0),
            "steps": ("steps", {"height": 0.10}, STAIRS_DURATION), "steps8": ("steps", {"height": 0.08}, STAIRS_DURATION)}


def run(job) -> tuple:
    robot, stack, name, seed, noisy, overrides = job
    warnings.simplefilter("ignore")
    from legato.robots import load_robot
    from legato.sim.runner import CommandPoint, SensorNoise
    from legato.sim.terrain import Terrain

    kind, params, duration = TERRAINS[name]
    parameters = {**_terrain_params(robot), **({"terrain_estimation": True} if kind == "steps" else {})}
    parameters.update({k: v for k, v in overrides.items() if k in parameters})  # --set wins
    noise = SensorNoise.realistic(load_robot(robot)[0]) if noisy else None
    terrain = Terrain(kind, params, seed=seed)
    log = _walk(robot, stack, seed, duration, [CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)],
                noise=noise, terrain=terrain, parameters=parameters, overrides=overrides)
    s = log.summary
    fell = bool(s["fell"] or s.get("failed"))
    stalled = kind == "steps" and not fell and not crossed_staircase(log, terrain)
    return (robot, stack, name, seed, fell, stalled, s.get("fall_time_s"),
            s["late_touchdowns"], s["touchdowns"], float(log.column("qpos", "base_x")[-1]))


def seeds_arg(text: str) -> list[int]:
    out = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out += list(range(int(a), int(b) + 1)) if b else [int(a)]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", nargs="+", default=["hyq", "anymal_c"])
    ap.add_argument("--stacks", nargs="+", default=["S1", "S3"])
    ap.add_argument("--terrains", nargs="+", default=["blocks", "rough"], choices=sorted(TERRAINS))
    ap.add_argument("--seeds", type=seeds_arg, default=seeds_arg("100-119"))
    ap.add_argument("--noise", action="store_true", help="realistic sensor noise (default: none, as the battery)")
    ap.add_argument("--set", action="append", default=[], type=_setting, metavar="KEY=VALUE")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    overrides = dict(args.set)
    jobs = [(r, st, t, sd, args.noise, overrides) for r in args.robots for st in args.stacks
            for t in args.terrains for sd in args.seeds]
    falls, stalls, total = collections.Counter(), collections.Counter(), collections.Counter()
    with ProcessPoolExecutor(args.workers) as ex:
        for robot, stack, name, seed, fell, stalled, t_fall, late, tds, x in ex.map(run, jobs):
            key = (robot, stack, name)
            total[key] += 1
            falls[key] += fell
            stalls[key] += stalled
            if fell:
                print(f"FELL {robot:9s} {stack} {name:6s} seed {seed}: at {t_fall:.2f} s, x {x:.2f} m, "
                      f"{late} of {tds} touch-downs by the time-out", flush=True)
            elif stalled:
                print(f"STALLED {robot:9s} {stack} {name:6s} seed {seed}: x {x:.2f} m at the end", flush=True)
    for key, n in sorted(total.items()):
        print(f"{key[0]:9s} {key[1]} {key[2]:6s}: {falls[key]} of {n} fell" + (f", {stalls[key]} stalled" if stalls[key] else ""))
    print(f"all: {sum(falls.values())} of {sum(total.values())} fell" + (f", {sum(stalls.values())} stalled" if sum(stalls.values()) else "")
          + (f" (with {overrides})" if overrides else ""))


if __name__ == "__main__":
    main()
