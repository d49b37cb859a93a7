#!/bin/sh
# Regenerates every picture in docs/ with `rotlab capture` (no display needed):
#   scripts/make-docs.sh [BUILD_DIR]        (default: build)
#   docs/panes-alpha-half.png   the three panes at α = ½ of a 160° turn about a tilted axis
#   docs/contact-sheet.png      the quaternion pane from α = 0 to 1, eight cells
#   docs/matrix-lerp-sheet.png  the matrix pane across a 170° turn: the cube squashes
#   docs/arcball-drag.png       an arcball drag in progress (docs/arcball-drag.input)
#   docs/demos/NAME.png         every demo of `rotlab --list-demos`, with its card
#                               (docs/lecture-guide.md shows them)
#   docs/quat-power.webp        the quaternion pane there and back, 3 s, captioned
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-build}
rotlab="$build_dir/rotlab"
[ -x "$rotlab" ] || { echo "make-docs.sh: no $rotlab (build first)" >&2; exit 2; }
docs="$root/docs"
capture() { env -u DISPLAY "$rotlab" capture "$@"; }

capture -o "$docs/panes-alpha-half.png" --size 1600x900 --alpha 0.5 \
  --from 1,0,0,0 --to aa:0.3,1,0.6,160
capture -o "$docs/contact-sheet.png" --size 1600x900 --pane quat --sheet 4x2 \
  --from 1,0,0,0 --to aa:0.3,1,0.6,160
capture -o "$docs/matrix-lerp-sheet.png" --size 1600x900 --pane matrix --sheet 5x1 \
  --from 1,0,0,0 --to aa:0,1,0,170
capture -o "$docs/arcball-drag.png" --size 1600x900 --alpha 0.5 \
  --input "$docs/arcball-drag.input"
capture -o "$docs/quat-power.webp" --size 1600x900 --pane quat --frames 46 --ping-pong \
  --fps 30 --from 1,0,0,0 --to aa:0.3,1,0.6,160 --caption "quaternion power: constant speed"
mkdir -p "$docs/demos"
rm -f "$docs"/demos/*.png
"$rotlab" --list-demos | while read -r name title; do
  capture -o "$docs/demos/$name.png" --size 1600x900 --demo "$name"
done
ls -l "$docs"/*.png "$docs"/*.webp "$docs"/demos/*.png
