"""Legato's WBC tick against PlaCo's DynamicsSolver on the same HyQ states, in one run
(`legato bench wbc --compare --placo`, or `python benchmarks/placo_compare.py`).

PlaCo pins another Pinocchio than Legato's, so it is installed (once) in a virtual environment
of its own, ~/.cache/legato/placo-venv (`pip install placo`), and run there by
legato/_placo_worker.py. The states are benchmark_wbc's random states (2-4 feet in stance).
PlaCo: the stance feet as hard point contacts (friction cones), the trunk's orientation and the
posture soft, one QP (its default solver); Legato: S1 (one weighted QP) and S3 (the cascade), the
same contacts as constraints and tasks. Times are medians of a tick: the model update and the
solve (PlaCo's update_kinematics, contact targets and solve(), timed from Python around them;
Legato's WBC tick by its C++ timer, the Python call left out).
"""
from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

import legato
from legato.bench import random_states

VENV = pathlib.Path(os.environ.get("XDG_CACHE_HOME", pathlib.Path.home() / ".cache")) / "legato" / "placo-venv"


def placo_python() -> str:
    py = VENV / "bin" / "python"
    if not py.exists():
        print(f"installing PlaCo in {VENV} (once; PlaCo pins another Pinocchio than Legato's)", flush=True)
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(py), "-m", "pip", "install", "-q", "placo"], check=True)
    return str(py)


def compare_placo(n_states: int = 2000, chunk: int = 100, out=None) -> dict:
    """Prints and returns PlaCo's and Legato's median tick [us] on the same random HyQ states.
    PlaCo (in its worker process, kept alive) and Legato's two stacks take the states in
    alternating chunks of `chunk` (100): this machine's speed drifts by up to 40 % over seconds, and
    so both see the same moments. Legato's ticks are cold: each state is solved without the
    previous one's active set (the states are unrelated)."""
    out = out or sys.stdout
    ctrl = legato.make_controller("hyq", stack="S1")
    states = list(random_states(ctrl, n_states, seed=0))
    nf = ctrl.model.n_feet
    arrays = {"quat": np.array([s[0] / np.linalg.norm(s[0]) for s in states]), "omega": np.array([s[1] for s in states]),
              "q": np.array([s[2] for s in states]), "v": np.array([s[3] for s in states]),
              "stance": np.array([[f in s[4] for f in range(nf)] for s in states])}
    prof = ctrl.profile
    ctrls = {stack: legato.make_controller("hyq", stack=stack) for stack in ("S1", "S3")}
    times = {"placo": [], "S1": [], "S3": []}
    solved = 0
    version = ""
    with tempfile.TemporaryDirectory() as tmp:
        np.savez(pathlib.Path(tmp) / "states.npz", **arrays)
        spec = {"states": str(pathlib.Path(tmp) / "states.npz"), "urdf": str(prof.urdf), "feet": list(prof.feet),
                "joints": list(ctrl.model.joint_names), "nominal": list(map(float, prof.nominal_posture)),
                "base": "base_link",
                "friction": float(prof.friction), "orientation_kp": 1000.0, "orientation_kd": 100.0,
                "height": float(prof.locomotion.get("nominal_height", 0.55))}
        (pathlib.Path(tmp) / "spec.json").write_text(json.dumps(spec))
        worker = pathlib.Path(__file__).with_name("_placo_worker.py")
        proc = subprocess.Popen([placo_python(), str(worker), str(pathlib.Path(tmp) / "spec.json")],
                                stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            for first in range(0, n_states, chunk):
                end = min(first + chunk, n_states)
                proc.stdin.write(f"{first} {end}\n")
                proc.stdin.flush()
                line = proc.stdout.readline()
                if not line:
                    raise RuntimeError(f"PlaCo's worker failed:\n{proc.stderr.read()}")
                res = json.loads(line)
                times["placo"] += res["times_us"]
                solved += res["solved"]
                version = res["placo"]
                for stack, c in ctrls.items():
                    for quat, omega, q, v, stance in states[first:end]:
                        for f in range(nf):
                            c.contacts.set_stance(f, f in stance)
                        c.wbc.reset_warm_start()
                        c.wbc.update(quat, omega, q, v)
                        times[stack].append(c.wbc.timings.total_us)
        finally:
            proc.stdin.close()
            proc.wait(timeout=60)
    med = {k: float(np.median(v[50:])) for k, v in times.items()}  # the first 50: warm-up
    p99 = {k: float(np.percentile(v[50:], 99)) for k, v in times.items()}
    print(f"PlaCo against Legato: HyQ, {n_states} random states (2-4 feet in stance), in alternating chunks of "
          f"{chunk}", file=out)
    print(f"PlaCo {version} DynamicsSolver: median {med['placo']:.1f} us (p99 {p99['placo']:.1f}), "
          f"{solved}/{n_states} solved", file=out)
    for stack in ("S1", "S3"):
        print(f"Legato {stack} tick (C++ timer): median {med[stack]:.1f} us (p99 {p99[stack]:.1f}), "
              f"x{med['placo'] / med[stack]:.2f} faster than PlaCo", file=out)
    return {"placo_us": med["placo"], "legato_us": {s: med[s] for s in ("S1", "S3")},
            "ratio": {s: med["placo"] / med[s] for s in ("S1", "S3")}}
