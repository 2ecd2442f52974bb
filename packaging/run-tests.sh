#!/bin/sh
# The README's test command, and what CI runs (.ci/run): installs the dependencies,
# builds everything, and runs the whole test suite. Also builds and tests the engine
# alone with no Qt anywhere, which proves the engine never needs it.
#
#   packaging/run-tests.sh            everything
#   DV_PRESET=asan packaging/run-tests.sh   the same under AddressSanitizer + UBSan
set -eu
cd "$(dirname "$0")/.."
preset="${DV_PRESET:-dev}"

packaging/install-deps.sh

echo "== engine alone (no Qt)"
cmake --preset engine-only >/dev/null
cmake --build --preset engine-only
ctest --preset engine-only

echo "== everything ($preset)"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
# Widgets render offscreen; xvfb-run gives an X server to what needs one (VTK views).
xvfb-run -a -s "-screen 0 1920x1200x24" ctest --preset "$preset"
