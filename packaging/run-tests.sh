#!/bin/sh
# The README's test command, and what CI runs (.ci/run): installs the dependencies,
# builds everything, and runs the whole test suite. Also builds and tests the engine
# alone with no Qt anywhere, which proves the engine never needs it, and builds the engine
# alone once more under AddressSanitizer + UBSan to run its tests and the fuzz replays
# (tests/fuzz: every seed and every input that once crashed a parser) there.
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

echo "== engine alone under ASan + UBSan (engine tests, fuzz replays)"
# A sanitizer report aborts the test instead of scrolling past (the preset sets the same).
export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
start=$(date +%s)
cmake --preset engine-asan >/dev/null
cmake --build --preset engine-asan
ctest --preset engine-asan
echo "== engine-asan stage took $(( $(date +%s) - start )) s"

echo "== everything ($preset)"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
# Widgets render offscreen; xvfb-run gives an X server to what needs one (VTK views).
xvfb-run -a -s "-screen 0 1920x1200x24" ctest --preset "$preset"
