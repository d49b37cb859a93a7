#!/bin/sh
# Regenerates tests/golden/*.png from cases.txt with the given build's rotlab:
#   tests/golden/regenerate.sh [BUILD_DIR]      (default: build)
# Look at every PNG it writes before committing them.
set -eu
golden_dir=$(cd "$(dirname "$0")" && pwd)
build_dir=${1:-build}
rotlab="$build_dir/rotlab"
[ -x "$rotlab" ] || { echo "regenerate.sh: no $rotlab (build first)" >&2; exit 2; }
grep -v '^#' "$golden_dir/cases.txt" | grep -v '^[[:space:]]*$' | while read -r name args; do
  args=$(printf '%s' "$args" | sed "s|@GOLDEN_DIR@|$golden_dir|g")
  # shellcheck disable=SC2086  # the arguments are split on purpose
  env -u DISPLAY "$rotlab" capture -o "$golden_dir/$name.png" $args
  echo "wrote $golden_dir/$name.png"
done
