"""The fast trots on the shipped defaults (README, "HyQ's fast trot", "ANYmal C's fast trot"):
random twists anywhere in a robot's trot envelope (commands up to 1.25 x its bounds, which the
shaping scales onto the boundary), the top speed forward and back, and 3 ms of actuation delay
at speeds from the top of the clipped range to the envelope's top; realistic sensor noise, S1 and
S3, MuJoCo's ground truth. Prints each fall and the count.

    python benchmarks/fast_trot_sweep.py [--robots hyq,anymal_c] [--commands 30] [--seeds 51,52,53]
                                         [--command-seed 6060] [--workers 2]
"""
from __future__ import annotations

import argparse
import itertools
import sys
import time
import warnings
from concurrent.futures import ProcessPoolExecutor

import numpy as np


def commands(robot: str, n: int, seed: int) -> list[dict]:
    from legato.locomotion import envelope, make_locomotion

    g = envelope(robot)["gaits"]["trot"]
    rng = np.random.default_rng(seed)
    bounds = {"vx": g["speed"], "vy": g["lateral_speed"], "yaw_rate": g["yaw_rate"]}
    out = [{k: round(float(rng.uniform(-1.25 * b, 1.25 * b)), 3) for k, b in bounds.items()} for _ in range(n)]
    out += [{"vx": 2.0 * g["speed"]}, {"vx": -2.0 * g["speed"]}]
    # 3 ms of delay from where the limits engage (torque_limits_speed) to the top.
    lo = min(make_locomotion(robot).parameters.torque_limits_speed, g["speed"])
    out += [{"vx": round(float(v), 3), "delay": 0.003} for v in np.linspace(lo, g["speed"], 3)]
    return out


def run(job) -> tuple:
    robot, stack, cmd, seed = job
    warnings.simplefilter("ignore")
    from legato.robots import load_robot
    from legato.sim.plant import PlantOptions
    from legato.sim.runner import CommandPoint, CommandSchedule, SensorNoise, Simulation

    point = dict(cmd)
    delay = point.pop("delay", None)
    sim = Simulation(robot, stack=stack, seed=seed, noise=SensorNoise.realistic(load_robot(robot)[0]),
                     plant=PlantOptions(actuation_delay=delay) if delay else None)
    s = sim.run(8.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, **point)])).summary
    return robot, stack, cmd, seed, bool(s["fell"] or s.get("failed"))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", default="hyq,anymal_c")
    ap.add_argument("--commands", type=int, default=30, help="random twists per robot")
    ap.add_argument("--seeds", default="51,52,53", help="noise seeds")
    ap.add_argument("--command-seed", type=int, default=6060)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    robots = args.robots.split(",")
    seeds = [int(s) for s in args.seeds.split(",")]
    jobs = [(r, st, c, sd) for r in robots for c in commands(r, args.commands, args.command_seed)
            for st, sd in itertools.product(("S1", "S3"), seeds)]
    t0 = time.perf_counter()
    falls = {r: 0 for r in robots}
    with ProcessPoolExecutor(args.workers) as ex:
        for robot, stack, cmd, seed, fell in ex.map(run, jobs):
            if fell:
                falls[robot] += 1
                print(f"FELL {robot} {stack} seed {seed} {cmd}", flush=True)
    n = len(jobs) // len(robots)
    for r in robots:
        print(f"{r:10s} {falls[r]} of {n} runs fell")
    print(f"{len(jobs)} runs in {time.perf_counter() - t0:.0f} s")
    return 1 if any(falls.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
