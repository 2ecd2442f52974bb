#!/bin/sh
# The README's main command: installs the dependencies, builds DV Studio, runs the main
# job on the example data in the repository, and opens the result in the studio.
#
# The example data are two real GRID corpus clips (tests/data/real/video; a real speaker,
# 25 fps) with the word alignment of one of them.
#
#   DV_NO_GUI=1 packaging/quickstart.sh    do everything but open the studio
set -eu
cd "$(dirname "$0")/.."
root="$(pwd)"

packaging/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release

bin="$root/build/release/bin"
work="${DV_QUICKSTART_DIR:-$root/build/quickstart}"
mkdir -p "$work/media"
cp -f tests/data/real/video/grid-id2_vcd_swwp2s.mpg "$work/media/swwp2s.mpg"
cp -f tests/data/real/video/grid-swwp2s.align "$work/media/swwp2s.align"
cp -f tests/data/real/video/grid-bbaf2n.mpg "$work/media/bbaf2n.mpg"

project="$work/example.dvproj"
"$bin/dvtool" new --force "$project"
"$bin/dvtool" import "$project" "$work/media"
"$bin/dvtool" info --utterances "$project"

if [ -z "${DV_NO_GUI:-}" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
    exec "$bin/dvstudio" "$project"
fi
echo "No display (or DV_NO_GUI set): open the project later with"
echo "  $bin/dvstudio $project"
