#!/usr/bin/env bash
# Legato's demo on a fresh machine: installs into a virtual environment, then runs `legato demo`
# (HyQ stands up and trots at 0.3 m/s for 10 s in MuJoCo; prints a summary and writes
# runs/demo.npz and runs/demo.json).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/_venv.sh
python -m pip install -q ".[sim]"
legato demo "$@"
