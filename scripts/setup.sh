#!/usr/bin/env bash
# Installs the Debian packages the build needs (when missing) and builds Release into build/.
# Run by demo.sh and test.sh.
#   ./scripts/setup.sh --demo [cmake args]   the command-line tool only: its packages and its one target
#   ./scripts/setup.sh [cmake args]          everything: tests, benchmarks, the Python module, the manual
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

demo=0
if [ "${1:-}" = "--demo" ]; then demo=1; shift; fi
# what the tool needs (cpp-httplib and nlohmann-json: its `serve`)
packages=(cmake g++ make pkg-config libcgal-dev libeigen3-dev libtbb-dev libboost-dev zlib1g-dev libcpp-httplib-dev nlohmann-json3-dev python3)
if [ "$demo" = 0 ]; then
  # the tests, the manual, the benchmarks' compressed data and the Python module
  packages+=(doxygen catch2 gzip python3-dev pybind11-dev python3-pybind11 python3-numpy)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  # no recommended packages: libcgal-dev recommends Qt and its tools, which the build never uses
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
if [ "$demo" = 1 ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSP_BUILD_TESTS=OFF -DSP_BUILD_BENCHMARKS=OFF -DSP_BUILD_PYTHON=OFF "$@" >/dev/null
  cmake --build build -j"$jobs" --target surface_partitioning
else
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSP_BUILD_TESTS=ON -DSP_BUILD_BENCHMARKS=ON -DSP_BUILD_PYTHON=ON "$@" >/dev/null
  cmake --build build -j"$jobs"
fi
