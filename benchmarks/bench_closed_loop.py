"""Closed-loop real-time factor of a headless trot (MuJoCo + controller, the Python loop and the C++ one), S1 and S3,
with and without logging, and the controller's time per tick while walking (median, p99).

    python benchmarks/bench_closed_loop.py [--robot hyq] [--duration 20] [--repeats 3]
"""
import argparse

from legato.bench import bench_loop

if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--robot", default="hyq")
    p.add_argument("--duration", type=float, default=20.0)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--stacks", nargs="+", default=["S1", "S3"])
    args = p.parse_args()
    bench_loop(robot=args.robot, duration=args.duration, stacks=args.stacks, repeats=args.repeats)
