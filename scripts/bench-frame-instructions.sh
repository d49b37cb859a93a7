#!/usr/bin/env bash
# Instructions per frame of bench/ui_frame_bench's full UI and of the Dear ImGui demo window,
# counted by valgrind's callgrind (llvmpipe's JIT code included): unlike milliseconds, the
# count does not change when other work shares the machine, so two trees can be compared on a
# busy machine. Each case runs 10 measured frames with collection on only inside them (the
# bench toggles it: input to glFinish, no start-up, JIT compilation, warm-up or swap); the
# total over 10 is one frame, the same to 0.1 M from run to run.
# llvmpipe rasterizes on the calling thread (LP_NUM_THREADS=0): its worker threads wait by
# spinning, which under valgrind counts scheduling, not work.
# Memory-bound work (clears, the swap) counts for less than it costs: the time figures of
# ui_frame_bench stay the budget; this only compares.
#   scripts/bench-frame-instructions.sh [BENCH_BINARY]   (default build/bench/ui_frame_bench)
set -euo pipefail
bench="${1:-build/bench/ui_frame_bench}"
command -v valgrind >/dev/null || { echo "bench-frame-instructions: valgrind is not installed" >&2; exit 2; }
[[ -x "$bench" ]] || { echo "bench-frame-instructions: no bench binary at $bench" >&2; exit 2; }
frames=10
instructions() {  # CASE
  LP_NUM_THREADS=0 BENCH_ONLY="$1" xvfb-run -a -s "-screen 0 1600x900x24" \
    valgrind --tool=callgrind --smc-check=all --collect-atstart=no \
      --callgrind-out-file=/dev/null "$bench" "$frames" 2>&1 |
    awk '/Collected/ {print $4}'
}
for case in full demo; do
  n=$(instructions "$case")
  echo "$case: $(( n / frames / 100000 )) x 0.1 M instructions per frame"
done
