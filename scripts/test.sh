#!/usr/bin/env bash
# The whole test suite, twice: a normal build (build/) and an ASan+UBSan build
# (build-asan/, -fsanitize=address,undefined -fno-sanitize-recover). Both must pass.
# Then the fuzz targets (build-fuzz/, clang + libFuzzer): each runs ROTLAB_FUZZ_SECONDS
# (default 30) from its seed corpus in tests/fuzz/ and must find nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $(id -u) -eq 0 ]]; then scripts/install-deps.sh; fi
jobs="$(nproc)"

echo "== normal build =="
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== sanitizer build (address, undefined) =="
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DROTLAB_SANITIZE=ON -DROTLAB_BUILD_BENCH=OFF
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE bench

echo "== fuzz targets (libFuzzer, ${ROTLAB_FUZZ_SECONDS:-30} s each) =="
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DROTLAB_FUZZ=ON -DROTLAB_BUILD_GUI=OFF -DROTLAB_BUILD_BENCH=OFF \
  -DROTLAB_FUZZ_SECONDS="${ROTLAB_FUZZ_SECONDS:-30}"
cmake --build build-fuzz -j"$jobs"
ctest --test-dir build-fuzz --output-on-failure -j"$jobs" -L fuzz
