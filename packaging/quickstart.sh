#!/bin/sh
# The README's main command: installs the dependencies, builds DV Studio, makes a project
# from the built-in sample corpus, annotates, builds the AAM and tracks it, and opens the
# result in the studio, playing the first utterance.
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
# §4.1: annotate 30 frames (the sample corpus's ground truth stands in for a person's
# clicks), build the appearance model, track every frame of every utterance.
"$bin/dvtool" landmarks import --ground-truth --frames 30 "$project"
"$bin/dvtool" aam build "$project"
"$bin/dvtool" track "$project"
"$bin/dvtool" info --utterances "$project"

if [ -z "${DV_NO_GUI:-}" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
    exec "$bin/dvstudio" --play "$project"
fi
echo "No display (or DV_NO_GUI set): open the project later with"
echo "  $bin/dvstudio --play $project"
