"""Prints median, p99 and max time per WBC tick for S1 and S3 (HyQ, random stance states).

    python benchmarks/bench_wbc.py [--states 3000] [--backend activeset proxqp]
    (`legato bench wbc` times the default back-end only)
"""
import argparse

from legato.bench import bench_wbc, print_bench

if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--states", type=int, default=3000)
    p.add_argument("--backend", nargs="+", default=["activeset", "proxqp"])
    args = p.parse_args()
    for backend in args.backend:
        print_bench(bench_wbc(args.states, backend=backend))
