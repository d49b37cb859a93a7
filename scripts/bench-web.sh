#!/usr/bin/env bash
# The web page's figures: transfer size gzipped (goal ≤ 1.5 MB), load to first frame in
# headless Chromium (goal ≤ 2 s), and the frame time at 1600x900 beside Dear ImGui's demo
# window built the same way, in the same run (goal ≤ 2.5×).
#   scripts/bench-web.sh [WEB_DIR] [RUNS]        (defaults: build-web, 5)
# Builds the page (scripts/build-web.sh) and the benchmark page first when they are stale.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
web_dir=${1:-$root/build-web}
runs=${2:-5}
cd "$root"
scripts/build-web.sh "$web_dir" > /dev/null  # configures, and builds the page if it is stale
export NODE_PATH=/usr/share/nodejs EMSDK_PYTHON=/usr/bin/python3
cmake --build "$web_dir" -j"$(nproc)" --target rotlab_web_bench > /dev/null
total=0
for f in index.html rotlab.js rotlab.wasm; do
  raw=$(stat -c %s "$web_dir/$f")
  gz=$(gzip -9 -c "$web_dir/$f" | wc -c)
  total=$((total + gz))
  printf '%-11s %9d bytes, gzipped %9d\n' "$f" "$raw" "$gz"
done
awk -v t="$total" 'BEGIN { printf "transfer, gzipped: %.2f MB (%d bytes; goal 1.5 MB)\n", t / 1e6, t }'
web_dir=$(cd "$web_dir" && pwd)
cd tests/web
[[ -d node_modules/puppeteer-core ]] || PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error
node bench.mjs "$web_dir" "$runs"
echo "($(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg))"
