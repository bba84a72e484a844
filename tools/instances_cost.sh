#!/usr/bin/env bash
# What the compiled instances (pipeline/protocol.hpp, cmake/instances/) save a program: compiles
# one file that trains the paper's four models, runs run_experiments and a design_study, once
# header-only and once with LEGO_COMPILED_INSTANCES, and each of cmake/instances/*.cpp; g++ -O3
# -std=c++17 -c, one compile at a time. Prints a Markdown table of wall seconds (docs/benchmarks.md).
#   tools/instances_cost.sh                 (from anywhere)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cxx="${CXX:-g++}"
[ -x /usr/bin/time ] || { echo "instances_cost.sh: needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }
eigen_inc="$(pkg-config --cflags-only-I eigen3 2>/dev/null || echo -I/usr/include/eigen3)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/program.cpp" <<'CPP'
#include "lego/paper.hpp"
int main(int argc, char**) {
  using namespace lego::pipeline;
  const Eigen::MatrixXd screw = Eigen::MatrixXd::Random(120, 30), dh = Eigen::MatrixXd::Random(105, 30);
  const LatentModels models = train_latent_models(screw, dh, {});
  std::vector<MotionSet> sets(argc);
  const auto cells = run_experiments(models, {Method::screw_isoae}, sets, ExperimentOptions{});
  std::vector<lego::retarget::HumanMotion> motions(argc);
  return int(cells.size() + design_study(models, motions, DesignStudyOptions{}).runs.size());
}
CPP
seconds() {  # seconds FILE [FLAG...]
  local file="$1"; shift
  /usr/bin/time -f '%e' -o "$tmp/time" "$cxx" -O3 -std=c++17 -DNDEBUG -I"$root/include" $eigen_inc "$@" -c "$file" -o "$tmp/out.o"
  cat "$tmp/time"
}
echo "| translation unit | seconds |"
echo "|---|---:|"
echo "| header-only (the templates instantiated here) | $(seconds "$tmp/program.cpp") |"
echo "| with \`LEGO_COMPILED_INSTANCES\` | $(seconds "$tmp/program.cpp" -DLEGO_COMPILED_INSTANCES) |"
for f in "$root"/cmake/instances/*.cpp; do
  echo "| \`cmake/instances/$(basename "$f")\` (once per build) | $(seconds "$f") |"
done
echo
echo "$("$cxx" --version | head -1); $(date -u '+%Y-%m-%d %H:%M') UTC; load average $(cut -d' ' -f1 /proc/loadavg) at the end."
