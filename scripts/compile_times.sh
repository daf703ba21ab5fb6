#!/usr/bin/env bash
# Compile-time figures (docs/benchmarks.md, "Compile time"):
#  1. the CPU time of every translation unit of a clean build with the test
#     command's release flags (-O2, assertions on), slowest first, and the total;
#  2. the user's file examples/04_urdf_pose_ik.cpp at -O2: header-only, and with
#     PREDIK_SEPARATE_COMPILATION (against libpredik, predik/config.hpp).
# Usage: scripts/compile_times.sh [BUILD_DIR]   (default build-times; wiped first)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/deps.sh time
dir=${1:-build-times}
log="$root/$dir.cpu.log"
rm -rf "$dir" "$log"
export PREDIK_CPU_LOG="$log"
CXX="$root/scripts/time_cxx.sh g++" PREDIK_CPU_LOG= meson setup "$dir" -Doptimization=2 -Ddebug=false -Db_ndebug=false >/dev/null
start=$(date +%s)
ninja -C "$dir" -j "$(nproc)" >/dev/null
end=$(date +%s)
echo "translation units of a clean build ($dir, $(nproc) jobs): CPU seconds (user + sys), peak MB"
grep '\.o$' "$log" | awk '{printf "%7.1f s %6.0f MB  %s\n", $1 + $2, $3 / 1024, $4}' | sort -rn | head -${TOP:-25}
grep '\.o$' "$log" | awk -v wall=$((end - start)) '{s += $1 + $2; n++} END {printf "total: %d translation units, %.0f s of CPU, %d s wall\n", n, s, wall}'
echo
echo "examples/04_urdf_pose_ik.cpp at -O2 (CPU seconds):"
flags=(-std=c++20 -O2 -Iinclude -Isrc $(pkg-config --cflags eigen3 urdfdom) -DPREDIK_HAS_URDFDOM=1)
/usr/bin/time -f "  header-only:        %U s user + %S s sys" g++ "${flags[@]}" -c examples/04_urdf_pose_ik.cpp -o /tmp/predik-04-h.o
/usr/bin/time -f "  linked (libpredik): %U s user + %S s sys" g++ "${flags[@]}" -DPREDIK_SEPARATE_COMPILATION=1 \
  -c examples/04_urdf_pose_ik.cpp -o /tmp/predik-04-l.o
rm -f /tmp/predik-04-h.o /tmp/predik-04-l.o
