#!/usr/bin/env bash
# Installs what is missing, then configures and builds Adit (Release, Ninja, ccache):
# everything, or the targets given (build.sh adit: the CLI and the engine only).
#   ADIT_BUILD_DIR   build folder (default: <repo>/build)
#   ADIT_CMAKE_ARGS  extra CMake arguments, e.g. "-DADIT_SANITIZE=ON"
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ADIT_BUILD_DIR:-$root/build}

bash "$root/packaging/install-deps.sh"
# shellcheck disable=SC2086
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${ADIT_BUILD_TYPE:-Release}" ${ADIT_CMAKE_ARGS:-} >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build" --parallel "$(nproc)" "${targets[@]}"
