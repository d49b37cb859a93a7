#!/bin/sh
# Animated capture, speed and size (the goals: encoding adds ≤ 50 % to the time to
# render the frames; the WebP ≤ 2 MB): 60 frames of one 533x820 pane (--pane quat
# --no-inspector at the default 1600x900) at 30 fps, as WebP and GIF (and MP4 when ffmpeg is
# installed). capture times its own halves (ROTLAB_CAPTURE_TIMES, app/capture/animation/animation_writer.h).
# The baseline is the same 60 frames rendered and not encoded (ROTLAB_CAPTURE_TIMES=
# render-only); each format then prints
#   wall: the whole run's wall time (rendering + what encoding adds) against the baseline's;
#   cpu:  the CPU time spent encoding (every thread) against the CPU time of rendering,
#         the fairer figure on a shared machine.
# Median of RUNS runs each.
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
percent() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%+.0f", 100 * a / b }'; }

# Runs capture RUNS times with ROTLAB_CAPTURE_TIMES=$1 writing $out/anim.$2, and leaves the
# medians in $render $render_cpu $encode $encode_cpu $size.
measure() {
  for f in render render_cpu encode encode_cpu; do : > "$out/$f"; done
  i=0
  while [ "$i" -lt "$runs" ]; do
    line=$(ROTLAB_CAPTURE_TIMES=$1 "$rotlab" capture -o "$out/anim.$2" --pane quat --no-inspector \
      --frames 60 --fps 30 --from 1,0,0,0 --to aa:0.3,1,0.6,160 2>&1 >/dev/null)
    # "capture: 60 frames 533x820: render 2.5 s (cpu 0.6 s), encode 2.8 s (cpu 0.7 s)"
    echo "$line" | sed 's/.*render \([0-9.]*\) s.*/\1/' >> "$out/render"
    echo "$line" | sed 's/.*render [0-9.]* s (cpu \([0-9.]*\) s).*/\1/' >> "$out/render_cpu"
    echo "$line" | sed 's/.*encode \([0-9.]*\) s.*/\1/' >> "$out/encode"
    echo "$line" | sed 's/.*encode [0-9.]* s (cpu \([0-9.]*\) s).*/\1/' >> "$out/encode_cpu"
    size=$(echo "$line" | sed 's/.*frames \([0-9x]*\):.*/\1/')
    i=$((i + 1))
  done
  render=$(median < "$out/render"); render_cpu=$(median < "$out/render_cpu")
  encode=$(median < "$out/encode"); encode_cpu=$(median < "$out/encode_cpu")
}

measure render-only webp
base=$render; base_cpu=$render_cpu
printf 'render alone, 60 frames %s: %s s wall, %s s cpu\n' "$size" "$base" "$base_cpu"
formats="webp gif"
command -v ffmpeg > /dev/null 2>&1 && formats="$formats mp4"
for format in $formats; do
  measure 1 "$format"
  total=$(awk -v r="$render" -v e="$encode" 'BEGIN { printf "%.3f", r + e }')
  bytes=$(wc -c < "$out/anim.$format")
  printf '%-4s wall %s s (%s %% on rendering alone); cpu: encode %s s beside render %s s (%s %%); %s bytes (%s MB)\n' \
    "$format" "$total" "$(percent "$(awk -v t="$total" -v b="$base" 'BEGIN { print t - b }')" "$base")" \
    "$encode_cpu" "$render_cpu" "$(percent "$encode_cpu" "$render_cpu")" \
    "$bytes" "$(awk -v b="$bytes" 'BEGIN { printf "%.2f", b / 1e6 }')"
done
echo "(goals: encoding ≤ +50 % of render; WebP ≤ 2 MB. The encoder runs on a thread beside the" \
     "rendering; MP4's encoding runs in ffmpeg, its CPU not counted. Median of $runs runs;" \
     "$(nproc) CPUs; load $(cut -d' ' -f1 /proc/loadavg); LP_NUM_THREADS=${LP_NUM_THREADS:-default})"
