#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan+UBSan) and runs each for SECONDS (default 600),
# two at a time, from the seed corpora in test/fuzz/corpus. Findings go to out/fuzz/<target>/.
#   ./scripts/run_fuzzers.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DSP_BUILD_TESTS=OFF -DSP_BUILD_BENCHMARKS=OFF -DSP_BUILD_FUZZERS=ON >/dev/null
targets=(fuzz_read_msh fuzz_read_vtk fuzz_read_vtu fuzz_read_inp fuzz_read_bdf fuzz_read_k fuzz_read_off fuzz_partition)
cmake --build build-fuzz -j2 --target "${targets[@]}"
run() {
  local t=$1 seeds
  case $t in fuzz_read_*) seeds=test/fuzz/corpus/${t#fuzz_read_} ;; *) seeds=test/fuzz/corpus/off ;; esac
  mkdir -p "out/fuzz/$t/corpus"
  cp -n "$seeds"/* "out/fuzz/$t/corpus/" 2>/dev/null || true
  ./build-fuzz/test/fuzz/../../bin/$t "out/fuzz/$t/corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -artifact_prefix="out/fuzz/$t/" -print_final_stats=1 >"out/fuzz/$t/log.txt" 2>&1
  echo "$t: exit $? ($(grep -c '' "out/fuzz/$t/log.txt") log lines; $(ls out/fuzz/$t | grep -c -E '^(crash|leak|timeout|oom)-' || true) findings)"
}
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  run "${targets[i]}" &
  [ $((i + 1)) -lt ${#targets[@]} ] && run "${targets[i+1]}" &
  wait
done
