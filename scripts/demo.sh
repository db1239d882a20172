#!/usr/bin/env bash
# Legato's demo on a fresh machine: installs into a virtual environment, then runs `legato demo`
# (HyQ standing: one whole-body solve per stack, with forces, torques and solve times).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/_venv.sh
python -m pip install -q .
legato demo "$@"
