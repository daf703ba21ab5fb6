#!/usr/bin/env bash
# Runs every `predik ...` command of README.md's shell blocks, as written, from
# the repository root, with the tool that scripts/planar4.sh builds
# (build/src/predik). Fails on the first command that fails.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
exe="$root/build/src/predik"
[ -x "$exe" ] || { echo "readme_examples: $exe is missing (run scripts/planar4.sh first)" >&2; exit 1; }
mapfile -t cmds < <(awk '/^```sh/ {inblock = 1; next} /^```/ {inblock = 0} inblock && /^predik / {print}' README.md)
((${#cmds[@]})) || { echo "readme_examples: no predik command found in README.md" >&2; exit 1; }
n=0
for c in "${cmds[@]}"; do
  echo "readme: $c" >&2
  # the command line exactly as the README gives it, with the tool's path in front
  bash -c "\"$exe\" ${c#predik }" >/dev/null
  n=$((n + 1))
done
echo "readme_examples: $n commands ran" >&2
