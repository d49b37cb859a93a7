#!/bin/sh
# Regenerates every picture in docs/ with `rotlab capture` (no display needed):
#   scripts/make-docs.sh [BUILD_DIR]        (default: build)
#   docs/panes-alpha-half.png   the three panes at α = ½ of a 160° turn about a tilted axis
#   docs/contact-sheet.png      the quaternion pane from α = 0 to 1, eight cells
#   docs/matrix-lerp-sheet.png  the matrix pane across a 170° turn: the cube squashes
#   docs/arcball-drag.png       an arcball drag in progress (docs/arcball-drag.input)
#   docs/drag-styles.png        one closed loop (docs/loop.input), arcball left, trackball right
#   docs/constrained-drag.png   a Shift-constrained drag (docs/constrained-drag.input)
#   docs/s3-small-turn.png      the S³ view of a 60° turn
#   docs/s3-near-half-turn.png  the S³ view of a 170° turn, the short way and the long way
#   docs/s3-full-turn.png       a drag across the hemisphere (θ ≈ 360°) with the S³ view
#   docs/demos/NAME.png         every demo of `rotlab --list-demos`, with its card
#                               (docs/lecture-guide.md shows them)
#   docs/quat-power.webp        the quaternion pane there and back, 3 s, captioned
#   docs/euler-turns.png        the three turns one by one: intrinsic XYZ (top) and extrinsic
#                               ZYX (below), the same rotation (needs imagemagick's convert)
#   docs/recorded-trajectory.png  a 200-pose TUM recording (docs/recorded-trajectory.tum.txt)
#                               at its own uneven times, Catmull-Rom, 4.2 s in, seen from the
#                               eye of docs/recorded-trajectory.state.json (the whole path)
#   docs/spline-schemes.png     five keys (docs/spline-five-keys.state.json), the quaternion pane
#                               in each scheme side by side: slerp, catmull-rom, squad; their
#                               speed plots with |ω′| (piecewise slerp's spikes at the keys)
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
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The loop demo: the quaternion pane and the inspector (x from 827) of both styles, side by side.
capture -o "$tmp/arcball.png" --size 1600x900 --input "$docs/loop.input"
capture -o "$tmp/trackball.png" --size 1600x900 --input "$docs/loop.input" \
  --state "$docs/trackball.state.json"
convert "$tmp/arcball.png" -crop 773x900+827+0 +repage "$tmp/a.png"
convert "$tmp/trackball.png" -crop 773x900+827+0 +repage "$tmp/t.png"
convert "$tmp/a.png" "$tmp/t.png" +append -define png:exclude-chunk=date,time "$docs/drag-styles.png"
capture -o "$docs/constrained-drag.png" --size 1600x900 --input "$docs/constrained-drag.input"
capture -o "$docs/s3-small-turn.png" --size 1600x900 --pane s3 --from 1,0,0,0 --to aa:0.3,1,0.6,60
capture -o "$tmp/short.png" --size 1600x900 --pane s3 --from 1,0,0,0 --to aa:0.3,1,0.6,170
capture -o "$tmp/long.png" --size 1600x900 --pane s3 --from 1,0,0,0 --to aa:0.3,1,0.6,170 \
  --state "$docs/long-way.state.json"
convert "$tmp/short.png" "$tmp/long.png" +append -define png:exclude-chunk=date,time "$docs/s3-near-half-turn.png"
capture -o "$tmp/full.png" --size 1600x900 --input "$docs/full-turn.input" --state "$docs/s3.state.json"
convert "$tmp/full.png" -crop 1240x900+0+0 +repage -define png:exclude-chunk=date,time "$docs/s3-full-turn.png"
capture -o "$docs/quat-power.webp" --size 1600x900 --pane quat --frames 46 --ping-pong \
  --fps 30 --from 1,0,0,0 --to aa:0.3,1,0.6,160 --caption "quaternion power: constant speed"
tmp=$(mktemp -d)
capture -o "$tmp/in.png" --size 1600x900 --pane euler --euler XYZ --sheet 4x1 \
  --from 1,0,0,0 --to euler:50,40,30 --alpha 1 --turns sweep
capture -o "$tmp/ex.png" --size 1600x900 --pane euler --euler ext:ZYX --sheet 4x1 \
  --from 1,0,0,0 --to euler:50,40,30 --alpha 1 --turns sweep
convert "$tmp/in.png" "$tmp/ex.png" -append -define png:exclude-chunk=date,time "$docs/euler-turns.png"
for scheme in slerp catmull-rom squad; do
  capture -o "$tmp/$scheme.png" --size 1600x900 --pane quat --state "$docs/spline-five-keys.state.json" \
    --scheme "$scheme" --caption "$scheme"
done
convert "$tmp/slerp.png" "$tmp/catmull-rom.png" "$tmp/squad.png" +append \
  -define png:exclude-chunk=date,time "$docs/spline-schemes.png"
rm -r "$tmp"
mkdir -p "$docs/demos"
capture -o "$docs/recorded-trajectory.png" --size 1600x900 --state "$docs/recorded-trajectory.state.json" \
  --keys "$docs/recorded-trajectory.tum.txt" --scheme catmull-rom --time 4.2
rm -f "$docs"/demos/*.png
"$rotlab" --list-demos | while read -r name title; do
  capture -o "$docs/demos/$name.png" --size 1600x900 --demo "$name"
done
ls -l "$docs"/*.png "$docs"/*.webp "$docs"/demos/*.png
