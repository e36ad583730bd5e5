#!/usr/bin/env bash
# Quick start, step 1: installs what is missing, builds, and partitions the bundled part.
#   ./scripts/demo.sh --serve [--port N]   also opens the interactive tool on the bundled part
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --demo
if [ "${1:-}" = "--serve" ]; then
  shift
  SP_WITH_BROWSER=0 ./scripts/setup_web.sh
  exec ./build/bin/surface_partitioning serve examples/data/plate_holes.off "$@"
fi
mkdir -p out
./build/bin/surface_partitioning partition examples/data/plate_holes.off \
  -o out/plate_holes_patches.ply --labels out/plate_holes.labels --report out/plate_holes_report.json
./build/bin/surface_partitioning histogram examples/data/plate_holes.off --patch 0 -o out/plate_holes_patch0_histogram.svg
echo
echo "Patch summary (out/plate_holes_report.json):"
python3 - <<'PY' 2>/dev/null || grep -o '"id": [0-9]*, "faces": [0-9]*' out/plate_holes_report.json
import json
r = json.load(open("out/plate_holes_report.json"))
print(f"  {r['input']['faces']} faces, {r['g1_patches']} G1 patches, {len(r['patches'])} patches")
for p in r["patches"]:
    print(f"  patch {p['id']:3d}: {p['faces']:6d} faces, area {p['area']:10.1f}, G1 patch {p['g1_patch']}, {p['surface']['type']}")
PY
echo
echo "Wrote out/plate_holes_patches.ply (open in MeshLab or ParaView), out/plate_holes.labels,"
echo "out/plate_holes_report.json and out/plate_holes_patch0_histogram.svg."
