#!/usr/bin/env bash
# The README's second command (run all tests) must be exactly what .ci/run executes.
set -euo pipefail
root=$1
readme_cmd=$(awk '/^```/{n++; next} n==1' "$root/README.md" | sed -n '2p' | sed 's/[[:space:]]*#.*$//')
ci_cmd=$(grep -vE '^[[:space:]]*(#|$|set |cd )' "$root/.ci/run" | sed 's/[[:space:]]*$//')
echo "README test command: '$readme_cmd'"
echo ".ci/run command:     '$ci_cmd'"
[[ -n "$readme_cmd" ]] || { echo "README has no second command in its first code block"; exit 1; }
[[ "$readme_cmd" == "$ci_cmd" ]] || { echo "they differ"; exit 1; }
# And the first block must hold exactly the two commands.
n=$(awk '/^```/{n++; next} n==1' "$root/README.md" | grep -c .)
[[ "$n" -eq 2 ]] || { echo "README's first code block has $n commands, expected 2"; exit 1; }
