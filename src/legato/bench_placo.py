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


def compare_placo(n_states: int = 2000, out=None) -> dict:
    """Prints and returns PlaCo's and Legato's median tick [us] on the same random HyQ states."""
    out = out or sys.stdout
    ctrl = legato.make_controller("hyq", stack="S1")
    states = list(random_states(ctrl, n_states, seed=0))
    nf = ctrl.model.n_feet
    arrays = {"quat": np.array([s[0] / np.linalg.norm(s[0]) for s in states]), "omega": np.array([s[1] for s in states]),
              "q": np.array([s[2] for s in states]), "v": np.array([s[3] for s in states]),
              "stance": np.array([[f in s[4] for f in range(nf)] for s in states])}
    legato_us = {}
    for stack in ("S1", "S3"):
        c = legato.make_controller("hyq", stack=stack)
        t = []
        for quat, omega, q, v, stance in states:
            for f in range(nf):
                c.contacts.set_stance(f, f in stance)
            c.wbc.update(quat, omega, q, v)
            t.append(c.wbc.timings.total_us)
        legato_us[stack] = float(np.median(t[50:]))
    prof = ctrl.profile
    with tempfile.TemporaryDirectory() as tmp:
        np.savez(pathlib.Path(tmp) / "states.npz", **arrays)
        spec = {"states": str(pathlib.Path(tmp) / "states.npz"), "urdf": str(prof.urdf), "feet": list(prof.feet),
                "joints": list(ctrl.model.joint_names), "nominal": list(map(float, prof.nominal_posture)),
                "base": "base_link",
                "friction": float(prof.friction), "orientation_kp": 1000.0, "orientation_kd": 100.0,
                "height": float(prof.locomotion.get("nominal_height", 0.55))}
        (pathlib.Path(tmp) / "spec.json").write_text(json.dumps(spec))
        worker = pathlib.Path(__file__).with_name("_placo_worker.py")
        res = subprocess.run([placo_python(), str(worker), str(pathlib.Path(tmp) / "spec.json")],
                             capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(f"PlaCo's worker failed:\n{res.stderr}")
        pl = json.loads(res.stdout.strip().splitlines()[-1])
    print(f"PlaCo against Legato: HyQ, {n_states} random states (2-4 feet in stance), one run", file=out)
    print(f"PlaCo {pl['placo']} DynamicsSolver: median {pl['median_us']:.1f} us (p99 {pl['p99_us']:.1f}), "
          f"{pl['solved']}/{pl['n']} solved", file=out)
    for stack, t in legato_us.items():
        print(f"Legato {stack} tick (C++ timer): median {t:.1f} us, x{pl['median_us'] / t:.2f} faster than PlaCo", file=out)
    return {"placo": pl, "legato_us": legato_us}
