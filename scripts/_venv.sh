# Sourced by demo.sh and test.sh: creates (once) and activates the virtual environment.
VENV=${LEGATO_VENV:-.venv}
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
fi
. "$VENV/bin/activate"
# The versions the figures were measured with (scripts/constraints.txt), for every pip call below.
export PIP_CONSTRAINT="$PWD/scripts/constraints.txt"
python -m pip install -q --upgrade pip
