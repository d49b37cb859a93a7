#!/usr/bin/env bash
# Builds rotlab's web page with Debian's emscripten into build-web/: index.html, rotlab.js,
# rotlab.wasm — a folder any static server can host. As root on a fresh Debian 12 it first
# installs what it needs (scripts/install-deps.sh) and fetches Dear ImGui's sources
# (third_party/fetch-imgui.sh).
#   scripts/build-web.sh [BUILD_DIR]        (default: build-web)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build-web}
if [[ $(id -u) -eq 0 ]]; then scripts/install-deps.sh; fi
third_party/fetch-imgui.sh
# Debian's emscripten: its own node modules (acorn) live in /usr/share/nodejs, and its tools
# run on Debian's python. Its cache is prebuilt and frozen: EM_CACHE stays unset.
export NODE_PATH=/usr/share/nodejs EMSDK_PYTHON=/usr/bin/python3
unset EM_CACHE
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
emcmake cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > /dev/null
cmake --build "$build_dir" -j"$(nproc)" --target rotlab_web
ls -l "$build_dir"/index.html "$build_dir"/rotlab.js "$build_dir"/rotlab.wasm
