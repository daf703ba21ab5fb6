#!/usr/bin/env bash
# A compiler wrapper that logs the CPU time of every call: CXX="scripts/time_cxx.sh g++" meson setup ...
# With PREDIK_CPU_LOG set (at build time), each call appends "user_s sys_s max_rss_kb output" to that
# file; without it, the compiler runs unwrapped. scripts/test.sh and scripts/compile_times.sh use it.
out=""; prev=""
for a in "$@"; do [ "$prev" = "-o" ] && out=$a; prev=$a; done
if [ -z "${PREDIK_CPU_LOG:-}" ] || [ ! -x /usr/bin/time ]; then exec "$@"; fi
exec /usr/bin/time -a -o "$PREDIK_CPU_LOG" -f "%U %S %M $out" "$@"
