#!/usr/bin/env bash
# Rewrites every program's block of docs/cli.md from its --help (the ctests cli_<program> check it).
#   tools/update_cli_doc.sh [BUILD_DIR]     (default build/release; build the examples first)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
version=$(sed -n 's/^project(lego VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
for source in examples/*.cpp; do
  name=$(basename "$source" .cpp)
  cmake -DEXE="$build/examples/$name" -DNAME="$name" -DSOURCE_DIR="$PWD" -DVERSION="$version" -DUPDATE=ON \
        -P tests/check_cli.cmake
done
