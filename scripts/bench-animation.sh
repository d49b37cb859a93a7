#!/bin/sh
# Animated capture, speed and size (issue 13's goals: encoding adds ≤ 50 % to the time to
# render the frames; the WebP ≤ 2 MB): 60 frames of the quaternion pane (--pane quat at the
# default 1600x900) at 30 fps, as WebP and GIF (and MP4 when ffmpeg is installed). capture
# times its own two halves (ROTLAB_CAPTURE_TIMES=1): rendering the frames (frame + readback)
# and encoding them (every addFrame and the final write). Median of RUNS runs each.
#   scripts/bench-animation.sh [BUILD_DIR] [RUNS]        (defaults: build, 3)
set -eu
build_dir=${1:-build}
runs=${2:-3}
rotlab="$build_dir/rotlab"
[ -x "$rotlab" ] || { echo "bench-animation.sh: no $rotlab (build first)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
unset DISPLAY

median() { sort -n | awk '{ v[NR] = $1 } END { printf "%.3f", v[int((NR + 1) / 2)] }'; }

formats="webp gif"
command -v ffmpeg > /dev/null 2>&1 && formats="$formats mp4"
for format in $formats; do
  : > "$out/render"; : > "$out/encode"
  i=0
  while [ "$i" -lt "$runs" ]; do
    line=$(ROTLAB_CAPTURE_TIMES=1 "$rotlab" capture -o "$out/anim.$format" --pane quat \
      --frames 60 --fps 30 --from 1,0,0,0 --to aa:0.3,1,0.6,160 2>&1 >/dev/null)
    # "capture: 60 frames 413x828: render 1.234 s, encode 0.456 s"
    echo "$line" | sed 's/.*render \([0-9.]*\) s.*/\1/' >> "$out/render"
    echo "$line" | sed 's/.*encode \([0-9.]*\) s.*/\1/' >> "$out/encode"
    size=$(echo "$line" | sed 's/.*frames \([0-9x]*\):.*/\1/')
    i=$((i + 1))
  done
  render=$(median < "$out/render")
  encode=$(median < "$out/encode")
  bytes=$(wc -c < "$out/anim.$format")
  percent=$(awk -v e="$encode" -v r="$render" 'BEGIN { printf "%.0f", 100 * e / r }')
  printf '%-4s 60 frames %s: render %s s, encode %s s (+%s %% of render), %s bytes (%.2f MB)\n' \
    "$format" "$size" "$render" "$encode" "$percent" "$bytes" \
    "$(awk -v b="$bytes" 'BEGIN { print b / 1e6 }')"
done
echo "(goals: encoding ≤ +50 % of render; WebP ≤ 2 MB. Median of $runs runs; $(nproc) CPUs;" \
     "LP_NUM_THREADS=${LP_NUM_THREADS:-default})"
