#!/usr/bin/env bash
# The test command: installs what is missing, builds, runs every test suite
# twice (optimized with assertions, then AddressSanitizer + UBSan with
# float-cast-overflow), warnings as errors, and prints one closing line
# "N passed, N failed".
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
extra=(clang-format)  # the test 'format'
[ -n "${PREDIK_CPU_LOG:-}" ] && extra+=(time)  # /usr/bin/time, for the CPU log below
if [ "${PREDIK_SKIP_SANITIZERS:-0}" != 1 ]; then
  bash scripts/deps.sh clang libclang-rt-14-dev lld "${extra[@]}" || exit 1  # the sanitizer pass: clang, linked by lld
else
  bash scripts/deps.sh "${extra[@]}" || exit 1
fi
jobs=$(nproc)
passed=0; failed=0
# PREDIK_CPU_LOG=PREFIX: the compilers of a new build dir run under scripts/time_cxx.sh, which logs every
# file's CPU time to PREFIX.PASS; each pass then prints its total and its heaviest files (.ci/run sets it)
cpu_log=${PREDIK_CPU_LOG:-}
cpu_summary() {  # log file, pass name
  [ -s "$1" ] || return 0
  grep '\.o$' "$1" | awk -v name="$2" '{c = $1 + $2; s += c; n++; if (c > 20) o++; if (c > m) {m = c; f = $4}}
    END {printf "[%s] compile CPU: %d files, %.0f s in all, %d over 20 s, heaviest %.1f s (%s)\n", name, n, s, o, m, f}'
  grep '\.o$' "$1" | awk '{printf "    %6.1f s  %s\n", $1 + $2, $4}' | sort -rn | head -5
}
run_suite() {  # name, build dir, meson setup args...
  local name=$1 dir=$2; shift 2
  if [ ! -f "$dir/build.ninja" ]; then
    local cxx=${CXX:-c++}
    [ -n "$cpu_log" ] && cxx="$root/scripts/time_cxx.sh $cxx"
    CXX=$cxx PREDIK_CPU_LOG= meson setup "$dir" "$@" >/dev/null || { echo "meson setup failed for $name"; failed=$((failed + 1)); return; }
  else
    meson configure "$dir" "$@" >/dev/null || { echo "meson configure failed for $name"; failed=$((failed + 1)); return; }
  fi
  [ -n "$cpu_log" ] && rm -f "$cpu_log.$name"
  PREDIK_CPU_LOG=${cpu_log:+$cpu_log.$name} ninja -C "$dir" -j "$jobs" >"$dir/build.out" 2>&1 || { tail -50 "$dir/build.out"; echo "build failed for $name"; failed=$((failed + 1)); return; }
  [ -n "$cpu_log" ] && cpu_summary "$cpu_log.$name" "$name"
  meson test -C "$dir" --print-errorlogs --num-processes "$jobs" --timeout-multiplier "${TIMEOUT_MULTIPLIER:-4}" |
    tee "$dir/test.out"
  local rc=${PIPESTATUS[0]} ok fail
  # meson's summary: "Ok: N", "Expected Fail: N" count as passed; "Fail", "Timeout", "Unexpected Pass" as failed.
  ok=$(grep -E '^(Ok|Expected Fail):' "$dir/test.out" | awk '{s += $NF} END {print s + 0}')
  fail=$(grep -E '^(Fail|Timeout|Unexpected Pass):' "$dir/test.out" | awk '{s += $NF} END {print s + 0}')
  if [ "$rc" -ne 0 ] && [ "$fail" -eq 0 ]; then fail=1; fi
  echo "[$name] ${ok:-0} test programs passed, ${fail:-0} failed"
  passed=$((passed + ${ok:-0})); failed=$((failed + ${fail:-0}))
}
# the release pass also builds the Python package for Debian's interpreter and runs its pytest suite (one test)
run_suite release build-test -Doptimization=2 -Ddebug=false -Db_ndebug=false -Dwerror=true \
  -Dpython=enabled -Dpython_interpreter=/usr/bin/python3
# The sanitizer pass is built with clang (SANITIZER_CXX=g++ for g++): at -O0 under
# ASan + UBSan it compiles the Eigen-heavy files in less than half of g++'s time,
# and the code is checked by a second compiler (the tests spell out the task types
# where clang 14 cannot deduce them; the examples, which use the short form, are
# left out of this pass). -O0: half of clang's -O1 compile time on these files;
# the tests run slower there, hence the longer timeouts (the QP solver of libpredik
# and the solver sizes the IK tests use most are compiled at -O1: src/lib/meson.build,
# tests/qp/meson.build). UBSan's null and alignment checks are
# left out: AddressSanitizer already stops on a null or wild access (with g++ they
# doubled the compile time of every file on Eigen's code); the other checks
# (overflow, float-to-int, shifts, bounds, ...) stay. lld links its programs in a
# quarter of the CPU time of GNU ld (0.7 s against 3.1 s for the largest).
if [ "${PREDIK_SKIP_SANITIZERS:-0}" != 1 ]; then
  CXX=${SANITIZER_CXX:-clang++} ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 TIMEOUT_MULTIPLIER=10 \
    run_suite sanitizers build-clang-asan -Doptimization=0 -Ddebug=false -Db_ndebug=false -Dwerror=true \
      -Db_sanitize=address,undefined "-Dcpp_link_args=-fsanitize=float-cast-overflow -fuse-ld=lld" \
      "-Dcpp_args=-fsanitize=float-cast-overflow -fno-sanitize=null,alignment" \
      -Db_lundef=false -Dcli=true -Dexamples=false
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
