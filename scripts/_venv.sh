# Sourced by demo.sh and test.sh: creates (once) and activates the virtual environment.
VENV=${LEGATO_VENV:-.venv}
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
fi
. "$VENV/bin/activate"
python -m pip install -q --upgrade pip
# The versions the figures were measured with (scripts/constraints.txt), for every pip call
# below: the installed packages and (pip >= 25.3: build constraints are separate) the isolated
# build environment, whose MuJoCo headers the C++ loop is compiled against.
export PIP_CONSTRAINT="$PWD/scripts/constraints.txt"
export PIP_BUILD_CONSTRAINT="$PWD/scripts/constraints.txt"
