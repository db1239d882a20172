#!/usr/bin/env bash
# Legato's test suite on a fresh machine: virtual environment, `pip install .[test]` (compiles the
# C++ core and the bindings; the test extra brings the simulation, the linter and the C++ build
# tools), the linter, a plain-CMake build of the C++ core with the allocation test and the C++
# examples, then ctest and pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/_venv.sh
python -m pip install -q ".[test]"

# Headless video (the video test; `legato scenario --video`) renders with EGL and Mesa's
# software driver, from Debian's packages. Installed only if missing and apt-get can.
if ! ldconfig -p | grep -q "libEGL_mesa.so.0" && command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
  (apt-get update -qq && apt-get install -y -qq libegl1 libgl1-mesa-dri >/dev/null) || echo "note: EGL not installed; the video test will be skipped"
fi

# The web viewer's test opens the page in headless Chromium, from Debian's packages; installed
# only if missing and apt-get can (without it that one test is skipped, and says why).
if ! command -v chromium >/dev/null && command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
  (apt-get update -qq && apt-get install -y -qq chromium >/dev/null) || echo "note: chromium not installed; the web viewer's browser test will be skipped"
fi

# Lint (pyproject.toml's [tool.ruff]).
ruff check src tests benchmarks scripts

# The C++ core from plain CMake, as a C++ program on a robot uses it (no Python involved at run time).
PREFIX=$(python -m cmeel cmake)
HYQ_URDF="$PREFIX/share/example-robot-data/robots/hyq_description/robots/hyq_no_sensors.urdf"
cmake -S . -B _build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release -DLEGATO_BUILD_TESTS=ON \
  -DLEGATO_NO_MALLOC_CHECK=ON -DCMAKE_PREFIX_PATH="$PREFIX" -DLEGATO_HYQ_URDF="$HYQ_URDF" >/dev/null
cmake --build _build/cpp -j 2
LD_LIBRARY_PATH="$PREFIX/lib:${LD_LIBRARY_PATH:-}" ctest --test-dir _build/cpp --output-on-failure

python -m pytest -q tests "$@"
