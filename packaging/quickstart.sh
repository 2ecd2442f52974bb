#!/bin/sh
# The README's main command: installs the dependencies, builds DV Studio, makes a project
# from the built-in sample corpus, annotates, builds the AAM and tracks it, discovers the
# dynamic visemes (gestures, super-features, the sweep over k and clustering at its knee),
# and opens the result in the studio, playing the first utterance.
#
# The sample corpus is SYNTHETIC: a rendered talking mouth speaking Harvard sentences with
# Festival's voice, with the true landmarks and articulation of every frame.
#
#   DV_NO_GUI=1 packaging/quickstart.sh    do everything but open the studio
#   DV_SENTENCES=300 packaging/quickstart.sh   (default 60)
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
"$bin/dvtool" new --force --from-sample --sentences "${DV_SENTENCES:-60}" "$project"
# §4.1: annotate 30 frames (the sample corpus's ground truth stands in for a person's
# clicks), build the appearance model, track every frame of every utterance.
"$bin/dvtool" landmarks import --ground-truth --frames 30 "$project"
"$bin/dvtool" aam build "$project"
"$bin/dvtool" track "$project"
"$bin/dvtool" info --utterances "$project"
# §4.2-4.4: cut the tracks into gestures, HMM super-features, sweep k (the knee plot is
# written beside the project), cluster at the knee and store the viseme model.
"$bin/dvtool" discover --png "$work/knee.png" --svg "$work/knee.svg" "$project"
"$bin/dvtool" visemes "$project"

if [ -z "${DV_NO_GUI:-}" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
    exec "$bin/dvstudio" --play "$project"
fi
echo "No display (or DV_NO_GUI set): open the project later with"
echo "  $bin/dvstudio --play $project"
