#!/bin/sh
# The README's main command: installs the dependencies, builds DV Studio, makes a project
# from the built-in sample corpus and opens it in the studio, playing the first utterance.
#
# The sample corpus is SYNTHETIC: a rendered talking mouth speaking Harvard sentences with
# Festival's voice, with the true landmarks and articulation of every frame.
#
#   DV_NO_GUI=1 packaging/quickstart.sh    do everything but open the studio
#   DV_SENTENCES=100 packaging/quickstart.sh
set -eu
cd "$(dirname "$0")/.."
root="$(pwd)"

packaging/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release

bin="$root/build/release/bin"
work="${DV_QUICKSTART_DIR:-$root/build/quickstart}"
mkdir -p "$work"
project="$work/sample.dvproj"
rm -rf "$work/sample-sample"
"$bin/dvtool" new --force --from-sample --sentences "${DV_SENTENCES:-20}" "$project"
"$bin/dvtool" info --utterances "$project"

if [ -z "${DV_NO_GUI:-}" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
    exec "$bin/dvstudio" --play "$project"
fi
echo "No display (or DV_NO_GUI set): open the project later with"
echo "  $bin/dvstudio --play $project"
