"""Legato's WBC tick against PlaCo's DynamicsSolver on the same HyQ states, in one run
(the same as `legato bench wbc --compare --placo`; see legato.bench_placo).

    python benchmarks/placo_compare.py [--states 2000]
"""
import argparse

from legato.bench_placo import compare_placo

if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--states", type=int, default=2000)
    compare_placo(p.parse_args().states)
