#!/bin/sh
# Capture speed, process start to PNG on disk (the targets: ≤ 0.5 s for one 1600x900
# capture, ≤ 6 s for a 60-frame sequence). Prints the median of RUNS runs of each.
#   scripts/bench-capture.sh [BUILD_DIR] [RUNS]        (defaults: build, 5)
# LP_NUM_THREADS (llvmpipe's rasterizer threads) is passed through when set.
set -eu
build_dir=${1:-build}
runs=${2:-5}
rotlab="$build_dir/rotlab"
[ -x "$rotlab" ] || { echo "bench-capture.sh: no $rotlab (build first)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# median_seconds CMD...: runs CMD $runs times, prints the median wall time in seconds.
median_seconds() {
  i=0
  : > "$out/times"
  while [ "$i" -lt "$runs" ]; do
    start=$(date +%s%N)
    "$@"
    end=$(date +%s%N)
    echo $(( (end - start) / 1000 )) >> "$out/times"
    i=$((i + 1))
  done
  sort -n "$out/times" | awk '{ t[NR] = $1 } END { printf "%.3f", t[int((NR + 1) / 2)] / 1e6 }'
}

unset DISPLAY
single=$(median_seconds "$rotlab" capture -o "$out/one.png" --size 1600x900)
sequence=$(median_seconds "$rotlab" capture -o "$out/seq.png" --size 1600x900 --frames 60)
sheet=$(median_seconds "$rotlab" capture -o "$out/sheet.png" --size 1600x900 --pane quat --sheet 4x2)
echo "capture 1600x900, start to PNG on disk:   ${single} s   (target 0.5 s)"
echo "capture --frames 60 at 1600x900:          ${sequence} s   (target 6 s)"
echo "capture --sheet 4x2 --pane quat:          ${sheet} s"
echo "(median of $runs runs; $(nproc) CPUs; LP_NUM_THREADS=${LP_NUM_THREADS:-default})"
