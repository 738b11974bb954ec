#!/usr/bin/env bash
# README command 2 (and what CI runs): install what is missing, build, run every test.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ADIT_BUILD_DIR:-$root/build}

bash "$root/packaging/build.sh"
# GUI tests need an X server; the whole suite runs inside one Xvfb.
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
chmod 700 "$XDG_RUNTIME_DIR"
xvfb-run -a -s "-screen 0 1280x800x24" \
  ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" --timeout 1200
# The readers' unit tests again under AddressSanitizer, UBSan and LeakSanitizer (build-asan/).
bash "$root/packaging/sanitize.sh"
