#!/usr/bin/env bash
# The whole test suite again, built with clang under AddressSanitizer + UndefinedBehaviorSanitizer
# (-O1, benchmarks off) in build-asan/. Any report fails the run. No Python module here: an
# instrumented module cannot load into Debian's uninstrumented interpreter.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang++ >/dev/null || { SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"; $SUDO apt-get update -qq; DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq clang >/dev/null; }
flags="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSP_BUILD_TESTS=ON -DSP_BUILD_BENCHMARKS=OFF -DSP_BUILD_PYTHON=OFF >/dev/null
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build build-asan -j"$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900
