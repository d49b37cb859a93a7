#!/usr/bin/env bash
# The web page's tests (tests/web/page.test.mjs) against a built page and a native build:
#   tests/web/run.sh [WEB_DIR] [NATIVE_BUILD_DIR]     (defaults: build-web, build)
# Needs /usr/bin/chromium and ImageMagick (scripts/install-deps.sh) and puppeteer-core, which
# `npm ci` installs from tests/web/package-lock.json (it downloads no browser).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
web_dir=$(cd "${1:-$root/build-web}" && pwd)
native_dir=$(cd "${2:-$root/build}" && pwd)
for f in index.html rotlab.js rotlab.wasm; do
  [[ -f "$web_dir/$f" ]] || { echo "tests/web/run.sh: no $web_dir/$f (scripts/build-web.sh)" >&2; exit 2; }
done
[[ -x "$native_dir/rotlab" ]] || { echo "tests/web/run.sh: no $native_dir/rotlab" >&2; exit 2; }
command -v node > /dev/null && node -e 'process.exit(Number(process.versions.node.split(".")[0]) < 18 ? 1 : 0)' ||
  { echo "tests/web/run.sh: needs node >= 18 (puppeteer-core 24)" >&2; exit 2; }
[[ -x /usr/bin/chromium ]] || { echo "tests/web/run.sh: no /usr/bin/chromium (apt-get install chromium)" >&2; exit 2; }
cd "$root/tests/web"
if [[ ! -d node_modules/puppeteer-core ]]; then
  PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error
fi
ROTLAB_WEB_DIR="$web_dir" ROTLAB_BIN="$native_dir/rotlab" node --test --test-concurrency=1 page.test.mjs
