#!/usr/bin/env bash
# The whole test suite, in four stages; all must pass.
#   1. The optimized build (build/, RelWithDebInfo, as scripts/build.sh makes it): the main
#      job's binary and the benchmarks, compiled with the flags users get; on them, the
#      benchmarks' smoke runs, the accuracy proof (scripts/accuracy.py) and the window opening
#      every demo (ctest labels bench, accuracy, demo-sweep). The code those two go through
#      runs under the sanitizers in stage 3 by other tests (the CLI's calc, capture --demo).
#   2. The web page built with emscripten (build-web/), driven in headless Chromium
#      (tests/web) beside stage 1's native binary.
#   3. Every other test, once, in the ASan+UBSan build (build-asan/, -fsanitize=address,
#      undefined -fno-sanitize-recover): the same assertions as an unsanitized run (x86-64's
#      SSE2 arithmetic rounds the same at every -O; the goldens are llvmpipe's pixels), with
#      every memory error, leak and undefined behaviour fatal besides. A second, unsanitized
#      run would repeat the same assertions for a third of CI's 15 minutes.
#   4. The fuzz targets (build-fuzz/, clang + libFuzzer): the seven run at once, each for
#      ROTLAB_FUZZ_SECONDS (default 30) from its seed corpus in tests/fuzz/; they must find
#      nothing.
# `cmake --build build && ctest --test-dir build` runs the whole suite unsanitized.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $(id -u) -eq 0 ]]; then scripts/install-deps.sh; fi
jobs="$(nproc)"
# Each stage says how long it took (CI's budget for the whole suite is 15 minutes).
# At the end, pass or fail, the list again: the last lines of a CI log show where time went.
stage_start=0  # the first stage reports the installation
stage_name="installation"
stage_times=()
stage() {
  stage_times+=("$(( SECONDS - stage_start )) s  $stage_name")
  echo "== $* (the stage before took $(( SECONDS - stage_start )) s) =="
  stage_start=$SECONDS
  stage_name=$*
}
summary() {
  local rc=$?
  if ((rc)); then stage_times+=("$(( SECONDS - stage_start )) s  $stage_name (failed, exit $rc)"); fi
  echo "== scripts/test.sh: $SECONDS s in all =="
  printf '   %s\n' "${stage_times[@]}"
}
trap summary EXIT

# The tests stage 1 runs on the optimized build; stage 3 runs all the others.
optimized_labels='bench|accuracy|demo-sweep'

stage "optimized build (rotlab, the benchmarks; the accuracy proof, every demo in the window)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$jobs" --target rotlab rotlab_bench rotlab_spline_bench ui_frame_bench \
  rotlab_accuracy_dump ui_layout_probe
ctest --test-dir build --output-on-failure -j"$jobs" -L "$optimized_labels"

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
# has dynamic TLS, so now and then LeakSanitizer's tracer would read a bogus range and die at
# exit ("Tracer caught signal 11", after the test passed). Off, LSan scans the threads'
# TLS as glibc lays it out today.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE "$optimized_labels"

stage "fuzz targets (libFuzzer, ${ROTLAB_FUZZ_SECONDS:-30} s each)"
# -O1 -g1 as in stage 3: for 30 s runs a faster build is worth more than faster executions.
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DROTLAB_FUZZ=ON -DROTLAB_BUILD_GUI=ON -DROTLAB_BUILD_BENCH=OFF \
  -DROTLAB_FUZZ_SECONDS="${ROTLAB_FUZZ_SECONDS:-30}"
# Only the fuzz binaries (GUI on for the demos the demo and link targets load; nothing of GL
# is built): the code they link is tested above.
cmake --build build-fuzz -j"$jobs" --target rotlab_fuzz_state_codec rotlab_fuzz_input_script \
  rotlab_fuzz_cli_values rotlab_fuzz_options rotlab_fuzz_keys_csv rotlab_fuzz_demo rotlab_fuzz_web_link
# The seven at once, so the stage's wall time stays the 30 s: on two cores each gets two
# sevenths of one.
ctest --test-dir build-fuzz --output-on-failure -j7 -L fuzz
stage "done: all stages passed"
