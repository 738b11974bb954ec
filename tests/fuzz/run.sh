#!/usr/bin/env bash
# tests/fuzz/run.sh SECONDS [TARGET...]: configures and builds the fuzz build (clang, ASan +
# UBSan + libFuzzer) in ADIT_FUZZ_BUILD_DIR (default build-fuzz/ in the repository), makes
# the seed corpora (make_corpus.sh), runs every target (or the TARGETs named, e.g. pcd bag)
# for SECONDS seconds each, and prints a Markdown table of executions and findings per
# target, also written to BUILD/fuzz-summary.md. Findings (crash-*, leak-*, timeout-*,
# oom-* inputs and the log) are kept in BUILD/fuzz/TARGET/. Exit status 1 if any target
# found something.
#   ADIT_CLI=path/to/adit   also seed from what the CLI makes (make_corpus.sh)
#   ADIT_FUZZ_JOBS=N        build jobs (default 1)
set -euo pipefail
secs=${1:?usage: tests/fuzz/run.sh SECONDS [TARGET...]}
shift
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${ADIT_FUZZ_BUILD_DIR:-$src/build-fuzz}

if [ ! -f "$build/CMakeCache.txt" ]; then
  nice -n 10 cmake -G Ninja -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DADIT_BUILD_FUZZ=ON -DADIT_BUILD_TESTS=OFF -DADIT_BUILD_GUI=OFF -DADIT_BUILD_BENCH=OFF
fi
nice -n 10 ninja -C "$build" -j "${ADIT_FUZZ_JOBS:-1}" adit_fuzz
bash "$src/tests/fuzz/make_corpus.sh" "$build/fuzz-seeds" "$build"

if [ $# -eq 0 ]; then
  set -- $(cd "$build/tests/fuzz" && ls adit_fuzz_* | grep -v make_seeds | sed 's/^adit_fuzz_//' | sort)
fi
summary=$build/fuzz-summary.md
rows=()
found=0
for t in "$@"; do
  bin=$build/tests/fuzz/adit_fuzz_$t
  dir=$build/fuzz/$t
  mkdir -p "$dir/corpus" "$dir/findings" "$build/fuzz-seeds/$t"
  rm -f "$dir"/findings/*
  echo "== $t ($secs s)"
  # -fork=1 with -ignore_crashes: one child at a time that is restarted after a finding, so
  # a run collects every crash, leak, timeout (10 s) and out-of-memory (malloc > 1 GiB or
  # RSS > 2 GiB) in its time instead of stopping at the first.
  nice -n 10 "$bin" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -max_total_time="$secs" \
    -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=65536 -artifact_prefix="$dir/findings/" \
    "$dir/corpus" "$build/fuzz-seeds/$t" >"$dir/fuzz.log" 2>&1 || true
  last=$(grep -E '^#[0-9]+: cov:' "$dir/fuzz.log" | tail -n 1 || true)
  execs=$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$last")
  cov=$(sed -E 's/.* cov: ([0-9]+).*/\1/' <<<"$last")
  corp=$(sed -E 's/.* corp: ([0-9]+).*/\1/' <<<"$last")
  ooms_timeouts_crashes=$(sed -E 's|.*oom/timeout/crash: ([0-9/]+).*|\1|' <<<"$last")
  artifacts=$(ls "$dir/findings" | wc -l)
  # The fork mode's log does not keep the children's reports: each kept input (up to 20) is
  # run again to name what it triggers (first report line, without addresses and values).
  kinds=$(for f in $(ls "$dir/findings" | head -n 20); do
    "$bin" -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 "$dir/findings/$f" 2>&1 |
      grep -m 1 -E 'runtime error|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|terminate called|fuzz harness' |
      sed -E "s|$src/||g" | sed -E 's/^==[0-9]+== ?//; s/0x[0-9a-f]+/ADDR/g; s/: runtime error: .*/: runtime error/; s/\(malloc\([0-9]+\)\)/(malloc)/' || true
  done | sort | uniq -c | awk '{c=$1; $1=""; printf "%s%s x%d", (n++ ? "; " : ""), substr($0,2), c}')
  [ "$artifacts" -gt 0 ] && found=1
  rows+=("| $t | $secs | ${execs:-?} | ${cov:-?} | ${corp:-?} | ${ooms_timeouts_crashes:-?} | $artifacts | ${kinds:--} |")
done

{
  echo "| target | seconds | executions | coverage (edges) | corpus | oom/timeout/crash | inputs kept | reports |"
  echo "|---|---:|---:|---:|---:|---:|---:|---|"
  printf '%s\n' "${rows[@]}"
} >"$summary"
echo
cat "$summary"
echo "(written to $summary; findings in $build/fuzz/TARGET/findings)"
exit "$found"
