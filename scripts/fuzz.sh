#!/usr/bin/env bash
# Fuzzes the input readers with libFuzzer under AddressSanitizer and UBSan
# (with float-cast-overflow): the URDF loader, the QP JSON reader, the
# target-motion CSV reader, the BVH reader (fuzz/fuzz_*.cpp).
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]   (default 60 s, every target)
#
# Installs clang and its runtime if missing, builds each target with a plain
# clang++ command line into ${FUZZ_BUILD:-build-fuzz}, first replays every input
# of fuzz/regressions/TARGET/ (each one crashed an earlier version), then
# fuzzes from the seeds (fuzz/corpus/TARGET/ and the test data); the corpus it
# grows is kept in $FUZZ_BUILD/corpus/TARGET, crashes in $FUZZ_BUILD/artifacts/.
# SECONDS_PER_TARGET = 0 replays the regressions only; FUZZ_SEED=N makes the
# mutation sequence reproducible (CI: FUZZ_SEED=1). Exit status 0 when
# nothing crashed. docs/fuzzing.md says how to run a long pass.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(urdf qp_json target_csv bvh)
build=${FUZZ_BUILD:-build-fuzz}

bash scripts/deps.sh clang libclang-rt-14-dev

mkdir -p "$build"
flags=(-std=c++20 -O1 -g -fno-omit-frame-pointer
       -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all
       -Iinclude $(pkg-config --cflags eigen3))
declare -A extra_flags=([urdf]="$(pkg-config --cflags urdfdom) -DPREDIK_HAS_URDFDOM=1" [qp_json]="" [target_csv]="" [bvh]="")
declare -A extra_libs=([urdf]="$(pkg-config --libs urdfdom)" [qp_json]="" [target_csv]="" [bvh]="")
declare -A seeds=([urdf]="fuzz/corpus/urdf tests/urdf/data data/robots tests/retarget/data"
                  [qp_json]="fuzz/corpus/qp_json tests/qp/data tests/data/qp"
                  [target_csv]="fuzz/corpus/target_csv tests/retarget/data"
                  [bvh]="fuzz/corpus/bvh tests/io/data")
declare -A max_len=([urdf]=16384 [qp_json]=8192 [target_csv]=4096 [bvh]=8192)

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${targets[@]}"; do
  exe="$build/fuzz_$t"
  if [ ! -x "$exe" ] || [ -n "$(find include "fuzz/fuzz_$t.cpp" -newer "$exe" -print -quit)" ]; then
    echo "fuzz: building $exe" >&2
    # shellcheck disable=SC2086
    nice -n 10 clang++ "${flags[@]}" ${extra_flags[$t]} "fuzz/fuzz_$t.cpp" -o "$exe" ${extra_libs[$t]}
  fi
  regressions=(fuzz/regressions/"$t"/*)
  if [ -e "${regressions[0]}" ]; then
    echo "fuzz: $t: replaying ${#regressions[@]} regression input(s)" >&2
    "$exe" -rss_limit_mb=2048 -timeout=10 "${regressions[@]}" >"$build/$t.regressions.log" 2>&1 ||
      { tail -40 "$build/$t.regressions.log"; echo "fuzz: $t: a regression input fails" >&2; status=1; continue; }
  fi
  [ "$seconds" -gt 0 ] || continue
  corpus="$build/corpus/$t"
  mkdir -p "$corpus" "$build/artifacts/$t"
  seed_dirs=()
  for d in ${seeds[$t]}; do [ -d "$d" ] && seed_dirs+=("$d"); done
  seed_opt=()
  [ -n "${FUZZ_SEED:-}" ] && seed_opt=(-seed="$FUZZ_SEED")
  if nice -n 10 "$exe" "${seed_opt[@]}" -max_total_time="$seconds" -max_len="${max_len[$t]}" -rss_limit_mb=2048 -timeout=10 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/$t/" "$corpus" "${seed_dirs[@]}" >"$build/$t.log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/$t.log" | grep -o '[0-9]*$' || echo "?")
    rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$build/$t.log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz: $t: $runs runs in ${seconds} s ($rate exec/s), corpus $(find "$corpus" -type f | wc -l) files, no crash"
  else
    tail -60 "$build/$t.log"
    echo "fuzz: $t: CRASH; the input is in $build/artifacts/$t/ (copy it to fuzz/regressions/$t/ once fixed)" >&2
    status=1
  fi
done
exit $status
