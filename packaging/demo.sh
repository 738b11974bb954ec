#!/usr/bin/env bash
# README command 1: install what is missing, build, and run the main job on the sample
# logs. Results go to <repo>/out/demo (or $1).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ADIT_BUILD_DIR:-$root/build}
out=${1:-$root/out/demo}

bash "$root/packaging/build.sh"
bash "$root/packaging/main-job.sh" "$build" "$out"
