#!/usr/bin/env bash
# Quick start, step 2: the same set-up, then the whole test suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
# The real clients of our FE outputs (Gmsh, VTK, CalculiX) and the browser; tests skip loudly without them.
./scripts/setup_clients.sh
./scripts/setup_web.sh
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir build --output-on-failure -j"$jobs" 2>&1 | tee build/ctest.log || status=$?
# The skipped tests (data or client absent), listed again at the end where they are seen.
skipped=$(sed -nE 's/^[[:space:]]*[0-9]+ - (.*) \((Skipped|Not Run)\)$/\1/p' build/ctest.log || true)
if [ "${status:-0}" -ne 0 ]; then exit "$status"; fi
# The same suite under ASan + UBSan (clang); SP_SANITIZERS=0 skips it.
if [ "${SP_SANITIZERS:-1}" != 0 ]; then
  ./scripts/test_sanitizers.sh
fi
if [ -n "$skipped" ]; then
  echo
  echo "test.sh: skipped (their data or client is absent; see the *** SKIPPED lines above):"
  echo "$skipped" | sed 's/^/  /'
fi
