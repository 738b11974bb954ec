#!/usr/bin/env bash
# tests/fuzz/cli_check.sh ADIT [BUILD]: every input of the fuzz corpora (BUILD/fuzz/TARGET/corpus
# and the seeds, as tests/fuzz/run.sh left them; BUILD defaults to build-fuzz/) given to the
# `adit` command that reads it: `info` for bags, `convert` for clouds, trajectories and maps,
# `project show`, `bundle show`, `simulate --print-params`. Each must exit 0, or 1 with a message
# naming the file; anything else (a crash, an internal error) is listed. Prints a Markdown table;
# exit status 1 if any input failed the rule.
set -uo pipefail
adit=${1:?usage: cli_check.sh ADIT [BUILD]}
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${2:-${ADIT_FUZZ_BUILD_DIR:-$src/build-fuzz}}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rows=()
bad=0

inputs() {  # inputs TARGET: the corpus and seed files of a target
  find "$build/fuzz/$1/corpus" "$build/fuzz-seeds/$1" -type f 2>/dev/null
}

# check TARGET EXT COMMAND...: copies each input to $work/in/input.EXT (with map.pgm / map.yaml
# next to it for the map targets), runs adit COMMAND with @IN replaced by that path.
check() {
  local target=$1 ext=$2
  shift 2
  local n=0 ok=0 refused=0 failed=0
  while IFS= read -r f; do
    rm -rf "$work/in" && mkdir -p "$work/in"
    local in="$work/in/input.$ext"
    cp "$f" "$in"
    printf 'P5\n4 3\n255\n%s' "$(printf '\376%.0s' 1 2 3 4 5 6 7 8 9 10 11 12)" >"$work/in/map.pgm"
    [ "$target" = map_pgm ] && printf 'image: input.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' >"$work/in/map.yaml"
    [ "$target" = map_png ] && printf 'image: input.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' >"$work/in/map.yaml"
    local args=()
    for a in "$@"; do args+=("${a//@IN/$in}"); done
    timeout 60 "$adit" "${args[@]}" >"$work/out" 2>"$work/err" </dev/null
    local code=$?
    n=$((n + 1))
    if [ $code -eq 0 ]; then
      ok=$((ok + 1))
    elif [ $code -eq 1 ] && grep -q "$work/in/" "$work/err"; then
      refused=$((refused + 1))
    else
      failed=$((failed + 1))
      bad=1
      mkdir -p "$build/fuzz/cli-failures/$target"
      cp "$f" "$build/fuzz/cli-failures/$target/"
      echo "$target: exit $code on $f: $(head -c 300 "$work/err")" >&2
    fi
  done < <(inputs "$target")
  local shown="${*//@IN/FILE}"
  shown="${shown//$work\/in\/map.yaml/MAP.yaml}"
  rows+=("| $target | adit ${shown//$work\//} | $n | $ok | $refused | $failed |")
}

check bag bag info @IN
check pcd pcd convert @IN "$work/out.ply"
check ply ply convert @IN "$work/out.pcd"
check tum tum convert @IN "$work/out.kitti"
check kitti kitti convert @IN "$work/out.tum"
check map_yaml yaml convert @IN "$work/out.yaml"
check map_pgm pgm convert "$work/in/map.yaml" "$work/out.yaml"
check map_png png convert "$work/in/map.yaml" "$work/out.yaml"
check scenario yaml simulate @IN --print-params
check bundle_archive aditbundle bundle show @IN
# project.json: the input becomes the project.json of a project folder.
n=0 ok=0 refused=0 failed=0
while IFS= read -r f; do
  rm -rf "$work/p.adit" && mkdir -p "$work/p.adit/runs" && cp "$f" "$work/p.adit/project.json"
  timeout 60 "$adit" project show "$work/p.adit" >"$work/out" 2>"$work/err" </dev/null
  code=$?
  n=$((n + 1))
  if [ $code -eq 0 ]; then ok=$((ok + 1)); elif [ $code -eq 1 ] && grep -q "project.json" "$work/err"; then
    refused=$((refused + 1))
  else
    failed=$((failed + 1)) bad=1
    echo "project_json: exit $code on $f: $(head -c 300 "$work/err")" >&2
  fi
done < <(inputs project_json)
rows+=("| project_json | adit project show DIR | $n | $ok | $refused | $failed |")

echo "| target | command | inputs | exit 0 | exit 1 naming the file | other |"
echo "|---|---|---:|---:|---:|---:|"
printf '%s\n' "${rows[@]}"
exit $bad
