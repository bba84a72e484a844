#!/usr/bin/env bash
# What including a lego header costs: for <Eigen/Dense> and every public header, one translation unit
# that holds only '#include <header>' and an empty main, compiled with `$CXX -O2 -std=c++17 -c`;
# wall time (best of --repeat runs) and peak memory of the compiler, and the time as a multiple of
# <Eigen/Dense>'s. Prints a Markdown table (docs/benchmarks.md keeps the last one) and, with --check,
# exits 1 when a target is missed: lego/lego.hpp <= 3x Eigen and <= 400 MB, every header of the
# generic floor <= 2x, every public header <= 5x.
#
#   tools/header_cost.sh [--repeat N] [--check] [HEADER...]     (from anywhere; default: every header)
#
# Measure on a quiet machine, one compile at a time (the default): two compiles share the cores'
# caches and read 10-30 % slower.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cxx="${CXX:-g++}"
repeat=3
check=0
headers=()
while [ $# -gt 0 ]; do
  case "$1" in
    --repeat) repeat="$2"; shift 2 ;;
    --check) check=1; shift ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "header_cost.sh: unknown option '$1'" >&2; exit 2 ;;
    *) headers+=("$1"); shift ;;
  esac
done
[ -x /usr/bin/time ] || { echo "header_cost.sh: needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }
eigen_inc="$(pkg-config --cflags-only-I eigen3 2>/dev/null || echo -I/usr/include/eigen3)"
if [ ${#headers[@]} -eq 0 ]; then
  mapfile -t headers < <(cd "$root/include" && find lego -name '*.hpp' -not -path '*/detail/*' | LC_ALL=C sort)
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# The headers that need an optional system library (CMake's LEGO_OPTIONAL_HEADERS) get its include
# directories; without the library they are left out.
mpi_inc="$(pkg-config --cflags-only-I ompi 2>/dev/null || true)"
if [ -z "$mpi_inc" ]; then
  kept=()
  for h in "${headers[@]}"; do [ "$h" = lego/core/mpi_map.hpp ] || kept+=("$h"); done
  headers=("${kept[@]}")
fi

# best_of HEADER -> "seconds megabytes" (the fastest run and its peak resident set).
best_of() {
  printf '#include <%s>\nint main() { return 0; }\n' "$1" > "$tmp/tu.cpp"
  local best="" mem="" extra=""
  [ "$1" = lego/core/mpi_map.hpp ] && extra="$mpi_inc"
  for _ in $(seq "$repeat"); do
    /usr/bin/time -f '%e %M' -o "$tmp/time" "$cxx" -O2 -std=c++17 -I"$root/include" $eigen_inc $extra -c "$tmp/tu.cpp" -o "$tmp/tu.o"
    read -r s kb < "$tmp/time"
    if [ -z "$best" ] || awk -v a="$s" -v b="$best" 'BEGIN{exit !(a<b)}'; then best="$s"; mem="$kb"; fi
  done
  echo "$best $((mem / 1024))"
}

# The generic floor (DESIGN): everything that is not the paper's layer.
floor_of() {
  case "$1" in
    lego/design/*|lego/retarget/*|lego/pipeline/*|lego/report/*|lego/paper.hpp) echo paper ;;
    *) echo generic ;;
  esac
}

read -r eigen_s eigen_mb < <(best_of Eigen/Dense)
echo "Compiler: $("$cxx" --version | head -1); flags: -O2 -std=c++17 -c; best of $repeat; $(nproc) cores."
echo
echo "| header | floor | seconds | × \`<Eigen/Dense>\` | peak MB | target |"
echo "|---|---|---:|---:|---:|---|"
printf '| `<Eigen/Dense>` | — | %.2f | 1.00 | %d | — |\n' "$eigen_s" "$eigen_mb"
failed=0
for h in "${headers[@]}"; do
  read -r s mb < <(best_of "$h")
  ratio="$(awk -v a="$s" -v b="$eigen_s" 'BEGIN{printf "%.2f", a/b}')"
  floor="$(floor_of "$h")"
  limit=5; target="≤ 5×"
  [ "$floor" = generic ] && { limit=2; target="≤ 2×"; }
  [ "$h" = lego/lego.hpp ] && { limit=3; target="≤ 3×, ≤ 400 MB"; }
  verdict=""
  if awk -v r="$ratio" -v l="$limit" 'BEGIN{exit !(r>l)}' || { [ "$h" = lego/lego.hpp ] && [ "$mb" -gt 400 ]; }; then
    verdict=" **missed**"; failed=1
  fi
  printf '| `%s` | %s | %.2f | %s | %d | %s%s |\n' "$h" "$floor" "$s" "$ratio" "$mb" "$target" "$verdict"
done
if [ "$check" = 1 ] && [ "$failed" = 1 ]; then
  echo "header_cost.sh: a target was missed (rows marked **missed**)" >&2
  exit 1
fi
