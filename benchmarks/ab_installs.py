"""Before/after in one run: `legato bench wbc` from two installs of Legato, alternating.

This machine's speed drifts by 15 to 40 % over minutes, so two builds timed one after the other
compare moments, not code. This script runs each install's `legato bench wbc` in turn, `rounds`
times, and prints, per stack and kind (cold: random states; warm: a closed-loop trot), every
round's median tick and the medians of the rounds, with the split (model, assembly, QP solve).

    python -m venv /tmp/before && /tmp/before/bin/pip install --no-build-isolation <old checkout>
    python benchmarks/ab_installs.py --before /tmp/before/bin/python [--after .venv/bin/python] [--rounds 4]

An A/A run (the same install twice) shows the harness's own spread: within 1 % here on a quiet
machine. Builds whose binaries differ only in layout can still differ by a few percent in code
neither changed (measured: the WBC assembly, 0.3 us).
"""
import argparse
import re
import statistics
import subprocess
import sys

COLD = re.compile(r"^(S[13]) \[\w+\] cold .*?tick \(from Python\) median ([\d.]+) us.*?model median ([\d.]+) us \| "
                  r"tasks\+QP build median ([\d.]+) us \| QP solve median ([\d.]+) us")
WARM = re.compile(r"^(S[13]) \[\w+\] warm .*?controller tick median ([\d.]+) us.*?\| model ([\d.]+) \| WPG [\d.]+ \| "
                  r"WBC assembly ([\d.]+) \| QP solve ([\d.]+)")


def run_once(python: str) -> dict:
    out = subprocess.run([python, "-m", "legato.cli", "bench", "wbc"], capture_output=True, text=True, check=True).stdout
    rows = {}
    for line in out.splitlines():
        for kind, pat in (("cold", COLD), ("warm", WARM)):
            m = pat.match(line)
            if m:
                rows[(m.group(1), kind)] = tuple(float(m.group(i)) for i in range(2, 6))
    if len(rows) != 4:
        raise RuntimeError(f"{python}: expected S1/S3 cold and warm lines from `legato bench wbc`, got:\n{out}")
    return rows


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--before", required=True, help="the Python of the install to compare against")
    p.add_argument("--after", default=sys.executable, help="the Python of the install under test (default: this one)")
    p.add_argument("--rounds", type=int, default=4)
    a = p.parse_args()
    runs = {"before": [], "after": []}
    for _ in range(a.rounds):
        for name in ("before", "after"):
            runs[name].append(run_once(getattr(a, name)))
    print(f"`legato bench wbc`, {a.rounds} alternating rounds; medians of the rounds [us]")
    print("stack kind  tick before -> after (x after/before) | model | assembly | QP solve | rounds' ticks before ; after")
    for key in sorted(runs["before"][0]):
        med = {n: [statistics.median(r[key][i] for r in runs[n]) for i in range(4)] for n in runs}
        b, f = med["before"], med["after"]
        rb = ", ".join(f"{r[key][0]:.1f}" for r in runs["before"])
        ra = ", ".join(f"{r[key][0]:.1f}" for r in runs["after"])
        print(f"{key[0]:5} {key[1]:5} {b[0]:.1f} -> {f[0]:.1f} (x{f[0] / b[0]:.2f}) | {b[1]:.1f} -> {f[1]:.1f} | "
              f"{b[2]:.1f} -> {f[2]:.1f} | {b[3]:.1f} -> {f[3]:.1f} | {rb} ; {ra}")


if __name__ == "__main__":
    main()
