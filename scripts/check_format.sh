#!/usr/bin/env bash
# Fails (and names the files) when a C++ file of the project is not formatted as .clang-format says.
# Usage: scripts/check_format.sh [SOURCE_ROOT]   (run as the test 'format'; fix with clang-format -i FILE)
set -uo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root" || exit 1
command -v clang-format >/dev/null || { echo "clang-format not found"; exit 77; }  # 77: skipped
mapfile -t files < <(find include src tests bench examples fuzz python/src -name '*.hpp' -o -name '*.cpp' | sort)
out=$(clang-format --dry-run --Werror "${files[@]}" 2>&1) && rc=0 || rc=$?
if [ "$rc" -ne 0 ]; then
  echo "not formatted as .clang-format says (clang-format -i FILE):"
  grep -oE '^[^:]+:[0-9]+' <<<"$out" | sort -u -t: -k1,1 | sed 's/^/  /'
  exit 1
fi
echo "${#files[@]} files formatted as .clang-format says"
