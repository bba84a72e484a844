#!/usr/bin/env bash
# Fuzz smoke run: tests/fuzz/run_smoke.sh BUILD_DIR [SECONDS_PER_TARGET=30]
# Configures a clang build with -DLEGO_BUILD_FUZZERS=ON in BUILD_DIR, builds every fuzz target
# (fuzz_xml, fuzz_mjcf, fuzz_urdf and fuzz_bvh when present) and runs each for SECONDS under
# ASan/UBSan, one target a core at a time (LEGO_FUZZ_JOBS), seeded with the real files of the shared
# data folder and tests/data/bad (copied into a temporary corpus at run time). Exits non-zero on any
# crash, leak, sanitizer report or timeout.
set -euo pipefail
build=${1:?usage: run_smoke.sh BUILD_DIR [SECONDS]}
mkdir -p "$build" && build=$(cd "$build" && pwd)  # absolute: the targets run from a temporary directory
seconds=${2:-30}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
data=${LEGO_SHARED_DATA_DIR:-$repo/../shared/data}
cxx=${CXX_FUZZ:-$(command -v clang++ || command -v clang++-14 || true)}
[ -n "$cxx" ] || { echo "run_smoke.sh: clang++ not found" >&2; exit 2; }

cmake -S "$repo" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLEGO_BUILD_FUZZERS=ON -DLEGO_BUILD_TESTS=OFF -DLEGO_BUILD_BENCHMARKS=OFF \
  -DLEGO_BUILD_EXAMPLES=OFF -DLEGO_INSTALL=OFF >/dev/null
targets=()
for t in fuzz_xml fuzz_mjcf fuzz_urdf fuzz_bvh; do
  [ -f "$repo/tests/fuzz/$t.cpp" ] && targets+=("$t")
done
cmake --build "$build" --target "${targets[@]}" -j2

mkdir -p "$build/fuzz-artifacts"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
seed() {  # seed DIR PATTERN... : copy matching files of the shared data and bad corpus into DIR
  local dir=$1; shift
  mkdir -p "$dir"
  for pat in "$@"; do
    if [ -d "$data" ]; then find "$data" -type f -iname "$pat" -exec cp -t "$dir" {} + 2>/dev/null || true; fi
    find "$repo/tests/data/bad" -type f -iname "$pat" -exec cp -t "$dir" {} + 2>/dev/null || true
  done
}
[ -d "$data" ] || echo "run_smoke.sh: no shared data at $data; seeding from tests/data/bad only"
# One target a core: each is a single process, and the smoke run's time is the CI's.
jobs=${LEGO_FUZZ_JOBS:-$(nproc)}
run_target() {  # run_target NAME: writes $work/NAME.out (summary) and $work/NAME.rc
  local t=$1 corpus="$work/$1"
  case $t in
    fuzz_xml) seed "$corpus" '*.xml' '*.urdf' ;;
    fuzz_mjcf) seed "$corpus" '*.xml' ;;
    fuzz_urdf) seed "$corpus" '*.urdf' ;;
    fuzz_bvh) seed "$corpus" '*.bvh' ;;
  esac
  echo "== $t: $(ls "$corpus" | wc -l) seeds, ${seconds}s" > "$work/$t.out"
  if (cd "$work" && "$build/tests/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -max_len=1048576 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-" "$corpus" 2>"$work/$t.log"); then
    grep -E "stat::number_of_executed_units|Done" "$work/$t.log" | tail -2 >> "$work/$t.out" || true
    echo 0 > "$work/$t.rc"
  else
    { echo "run_smoke.sh: $t FAILED"; tail -40 "$work/$t.log"; } >> "$work/$t.out"
    echo 1 > "$work/$t.rc"
  fi
}
for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_target "$t" &
done
wait
status=0
for t in "${targets[@]}"; do
  cat "$work/$t.out"
  [ "$(cat "$work/$t.rc" 2>/dev/null)" = 0 ] || status=1
done
exit $status
