#!/usr/bin/env bash
# Installs every Debian 12 package rotlab needs to build, run and test. Run as root.
set -euo pipefail
packages=(
  # toolchain
  build-essential cmake pkg-config
  # libraries
  libglm-dev libimgui-dev libglfw3-dev libosmesa6-dev libpng-dev nlohmann-json3-dev
  python3 python3-glad fonts-dejavu-core
  # capture's animations: WebP, GIF and its palette (MP4 runs ffmpeg, below, when installed)
  libwebp-dev libgif-dev libimagequant-dev
  # tests and benchmarks
  libgtest-dev libbenchmark-dev libeigen3-dev python3-mpmath python3-scipy
  xvfb xauth xdotool x11-xserver-utils imagemagick
  python3-pil ffmpeg
  # fuzzing (tests/fuzz): clang with libFuzzer's runtime
  clang libclang-rt-14-dev
  # the web page (scripts/build-web.sh, tests/web): Debian's emscripten 3.1.6, dpkg-dev for
  # `apt-get source imgui` (third_party/fetch-imgui.sh), fonttools to subset the fonts,
  # Chromium for the page's tests (node and npm come with the machine, not from Debian)
  emscripten dpkg-dev python3-fonttools chromium
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
