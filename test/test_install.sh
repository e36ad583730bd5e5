#!/usr/bin/env bash
# Installs the package into a temporary prefix, then configures, builds and runs a separate
# project that uses it through find_package(Surface_partitioning REQUIRED).
#   test_install.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/include/CGAL/Surface_partitioning/hybrid_partition.h"
cmake -S "$source/test/downstream" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/downstream" "$source/examples/data/plate_holes.off" 16
