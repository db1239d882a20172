"""Wall time of the whole scenario matrix (2 robots x 5 terrains x 2 stacks, 15 s of walking each)
with 1 and 2 worker processes, and the speed-up.

    python benchmarks/bench_matrix.py [--workers 1 2] [--duration 15]
"""
import argparse
import tempfile
import time

from legato.scenario import matrix_scenarios, run_many

if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    p.add_argument("--duration", type=float, default=15.0)
    args = p.parse_args()
    scenarios = matrix_scenarios(args.duration)
    times = {}
    for w in args.workers:
        with tempfile.TemporaryDirectory() as out:
            t0 = time.perf_counter()
            results = run_many(scenarios, out, workers=w, progress=False)
            times[w] = time.perf_counter() - t0
        falls = sum(r.get("falls", 0) for r in results)
        print(f"{len(scenarios)} scenarios, {w} worker(s): {times[w]:.1f} s wall ({falls} falls)", flush=True)
    base = times[args.workers[0]]
    for w in args.workers[1:]:
        print(f"speed-up {args.workers[0]} -> {w} workers: {base / times[w]:.2f}x")
