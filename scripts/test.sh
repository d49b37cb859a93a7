#!/usr/bin/env bash
# The whole test suite: a normal build (build/), the web page built with emscripten
# (build-web/) and driven in headless Chromium (tests/web), and an ASan+UBSan build
# (build-asan/, -fsanitize=address,undefined -fno-sanitize-recover). All must pass.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $(id -u) -eq 0 ]]; then scripts/install-deps.sh; fi
jobs="$(nproc)"

echo "== normal build =="
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== web page (emscripten build, headless Chromium) =="
web_start=$(date +%s)
scripts/build-web.sh build-web
tests/web/run.sh build-web build
echo "web build + tests: $(( $(date +%s) - web_start )) s"

echo "== sanitizer build (address, undefined) =="
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DROTLAB_SANITIZE=ON -DROTLAB_BUILD_BENCH=OFF
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE bench
