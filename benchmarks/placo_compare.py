"""Legato's WBC tick against PlaCo's DynamicsSolver on the same HyQ states, in one run
(the same as `legato bench wbc --compare --placo`; see legato.bench_placo).

    python benchmarks/placo_compare.py [--states 2000] [--chunk 100]
"""
import argparse

from legato.bench_placo import compare_placo

if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--states", type=int, default=2000)
    p.add_argument("--chunk", type=int, default=100, help="states per alternating chunk of PlaCo and Legato")
    a = p.parse_args()
    compare_placo(a.states, chunk=a.chunk)
