#!/usr/bin/env bash
# README command 1: install what is missing, build what the demo runs (the adit CLI and the
# engine; `cmake --build build` or packaging/test.sh builds the studio, tests and benchmarks
# too), and run the main job on the sample logs. Results go to <repo>/out/demo (or $1).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ADIT_BUILD_DIR:-$root/build}
out=${1:-$root/out/demo}

bash "$root/packaging/build.sh" adit
bash "$root/packaging/main-job.sh" "$build" "$out"
