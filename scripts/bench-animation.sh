#!/bin/sh
# Animated capture, speed and size (issue 13's goals: encoding adds ≤ 50 % to the time to
# render the frames; the WebP ≤ 2 MB): 60 frames of the quaternion pane (--pane quat at the
# default 1600x900) at 30 fps, as WebP and GIF (and MP4 when ffmpeg is installed). capture
# times its own two halves (ROTLAB_CAPTURE_TIMES=1): rendering the frames (frame + readback)
# and encoding them (every addFrame and the final write), in wall time and in the process's
# CPU time (the fairer figure on a shared machine). Median of RUNS runs each.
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
  for f in render render_cpu encode encode_cpu; do : > "$out/$f"; done
  i=0
  while [ "$i" -lt "$runs" ]; do
    line=$(ROTLAB_CAPTURE_TIMES=1 "$rotlab" capture -o "$out/anim.$format" --pane quat \
      --frames 60 --fps 30 --from 1,0,0,0 --to aa:0.3,1,0.6,160 2>&1 >/dev/null)
    # "capture: 60 frames 413x828: render 2.5 s (cpu 0.6 s), encode 2.8 s (cpu 0.7 s)"
    echo "$line" | sed 's/.*render \([0-9.]*\) s.*/\1/' >> "$out/render"
    echo "$line" | sed 's/.*render [0-9.]* s (cpu \([0-9.]*\) s).*/\1/' >> "$out/render_cpu"
    echo "$line" | sed 's/.*encode \([0-9.]*\) s.*/\1/' >> "$out/encode"
    echo "$line" | sed 's/.*encode [0-9.]* s (cpu \([0-9.]*\) s).*/\1/' >> "$out/encode_cpu"
    size=$(echo "$line" | sed 's/.*frames \([0-9x]*\):.*/\1/')
    i=$((i + 1))
  done
  render=$(median < "$out/render"); render_cpu=$(median < "$out/render_cpu")
  encode=$(median < "$out/encode"); encode_cpu=$(median < "$out/encode_cpu")
  bytes=$(wc -c < "$out/anim.$format")
  printf '%-4s 60 frames %s: render %s s wall / %s s cpu; encode %s s wall (+%s %%) / %s s cpu (+%s %%); %s bytes (%s MB)\n' \
    "$format" "$size" "$render" "$render_cpu" "$encode" \
    "$(awk -v e="$encode" -v r="$render" 'BEGIN { printf "%.0f", 100 * e / r }')" "$encode_cpu" \
    "$(awk -v e="$encode_cpu" -v r="$render_cpu" 'BEGIN { printf "%.0f", 100 * e / r }')" \
    "$bytes" "$(awk -v b="$bytes" 'BEGIN { printf "%.2f", b / 1e6 }')"
done
echo "(goals: encoding ≤ +50 % of render; WebP ≤ 2 MB. cpu = the capture process's CPU time," \
     "all threads; MP4's encoding runs in ffmpeg, not counted there. Median of $runs runs;" \
     "$(nproc) CPUs; load $(cut -d' ' -f1 /proc/loadavg); LP_NUM_THREADS=${LP_NUM_THREADS:-default})"
