#!/usr/bin/env bash
# The Python package: installs what is missing, builds the `predik` module for
# Debian's /usr/bin/python3 (in build-python/), and runs the planar experiment
# from Python, writing its figure to ${1:-out/python}/planar4.png.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/deps.sh
[ -f build-python/build.ninja ] ||
  meson setup build-python -Dbuildtype=release -Dtests=false -Dexamples=false -Dcli=false \
    -Dpython=enabled -Dpython_interpreter=/usr/bin/python3 >/dev/null
ninja -C build-python -j "$(nproc)" >&2
out=${1:-out/python}
mkdir -p "$out"
PYTHONPATH=build-python/python /usr/bin/python3 python/examples/planar4.py "$out/planar4.png"
echo "python: figure in $out/planar4.png; use the module with PYTHONPATH=$root/build-python/python" >&2
