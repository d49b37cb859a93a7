#!/usr/bin/env bash
# The whole test suite, in four stages; all must pass.
#   1. The optimized build (build/, RelWithDebInfo, as scripts/build.sh makes it): the main
#      job's binary and the benchmarks, compiled with the flags users get, the benchmarks
#      smoke-run (ctest -L bench).
#   2. The web page built with emscripten (build-web/), driven in headless Chromium
#      (tests/web) beside stage 1's native binary.
#   3. Every other test, once, in the ASan+UBSan build (build-asan/, -fsanitize=address,
#      undefined -fno-sanitize-recover): the same assertions as an unsanitized run (x86-64's
#      SSE2 arithmetic rounds the same at every -O; the goldens are llvmpipe's pixels), with
#      every memory error, leak and undefined behaviour fatal besides. A second, unsanitized
#      run would repeat the same assertions for a third of CI's 15 minutes.
#   4. The fuzz targets (build-fuzz/, clang + libFuzzer): each runs ROTLAB_FUZZ_SECONDS
#      (default 30) from its seed corpus in tests/fuzz/ and must find nothing.
# `cmake --build build && ctest --test-dir build` runs the whole suite unsanitized.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $(id -u) -eq 0 ]]; then scripts/install-deps.sh; fi
jobs="$(nproc)"
# Each stage says how long it took (CI's budget for the whole suite is 15 minutes).
stage_start=0  # the first stage reports the installation
stage() { echo "== $* (the stage before took $(( SECONDS - stage_start )) s) =="; stage_start=$SECONDS; }

stage "optimized build (the rotlab binary, the benchmarks)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$jobs" --target rotlab rotlab_bench rotlab_spline_bench ui_frame_bench
ctest --test-dir build --output-on-failure -j"$jobs" -L bench

stage "web page (emscripten build, headless Chromium)"
scripts/build-web.sh build-web
tests/web/run.sh build-web build

stage "every test, sanitizer build (address, undefined)"
# src/ at -O1 (assertions on, as in Debug), the sanitizers' own advice: the tests run a fifth
# faster than at -O0 (the test code itself compiles at -O0: tests/CMakeLists.txt). -g1 (line
# tables) is all a report's stack needs, and compiles a fifth faster than -g.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DROTLAB_SANITIZE=ON \
  -DROTLAB_BUILD_BENCH=OFF
cmake --build build-asan -j"$jobs"
# intercept_tls_get_addr=0: GCC 12's sanitizer runtime guesses a pre-2.25 glibc header in front
# of a dynamic TLS block whenever the block starts 16 bytes past a page; Mesa's dlopen'd driver
# has dynamic TLS, so now and then LeakSanitizer's tracer read a bogus range and died at exit
# ("Tracer caught signal 11", after the test passed; CI stop 17). Off, LSan scans the threads'
# TLS as glibc lays it out today.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE bench

stage "fuzz targets (libFuzzer, ${ROTLAB_FUZZ_SECONDS:-30} s each)"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DROTLAB_FUZZ=ON -DROTLAB_BUILD_GUI=OFF -DROTLAB_BUILD_BENCH=OFF \
  -DROTLAB_FUZZ_SECONDS="${ROTLAB_FUZZ_SECONDS:-30}"
# Only the fuzz binaries: the code they link is tested above.
cmake --build build-fuzz -j"$jobs" --target rotlab_fuzz_state_codec rotlab_fuzz_input_script rotlab_fuzz_cli_values
ctest --test-dir build-fuzz --output-on-failure -j"$jobs" -L fuzz
stage "done: all stages passed"
