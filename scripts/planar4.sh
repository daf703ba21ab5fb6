#!/usr/bin/env bash
# The main job: the paper's planar 4-DoF experiment (Sec. IV-A/B) for all four
# methods. Installs what is missing, builds, writes CSV, figures and metrics to
# ${1:-out/planar4}.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/deps.sh
[ -f build/build.ninja ] || meson setup build -Dbuildtype=release -Dtests=false >/dev/null
ninja -C build -j "$(nproc)" src/predik >&2
out=${1:-out/planar4}
./build/src/predik planar4 --all --out "$out"
echo "planar4: results in $out" >&2
