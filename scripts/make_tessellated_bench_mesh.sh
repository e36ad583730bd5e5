#!/bin/sh
# The benchmark's tessellated mesh (issue 31): a CAD "export STL" of the 2M-face part's
# B-rep, about 2M triangles, made by OpenCASCADE's incremental mesher as the tessellated
# data of ../shared/data were (benchmark/tessellate/tessellate_brep.cpp). Installs the
# OpenCASCADE development packages when they are missing (apt-get; run as root).
#
#   scripts/make_tessellated_bench_mesh.sh [BREP] [OUT.off]
#
# Defaults: ../shared/data/cad/fused_primitives/fused_primitives.brep and
# build/bench_data/fused_primitives_stl_2M.off, where bench_pipeline looks for it.
# The deflections (4e-7 of the diagonal, 0.1 rad) give 1.9M triangles on that part; the
# mesher takes about 9 minutes and 19 GB on the reference machine (2 cores).
set -eu
cd "$(dirname "$0")/.."
brep=${1:-../shared/data/cad/fused_primitives/fused_primitives.brep}
out=${2:-build/bench_data/fused_primitives_stl_2M.off}
[ -f "$brep" ] || { echo "make_tessellated_bench_mesh: no B-rep $brep" >&2; exit 1; }
occ=/usr/include/opencascade
if [ ! -f $occ/BRepMesh_IncrementalMesh.hxx ] || [ ! -f $occ/NCollection_AliasedArray.hxx ]; then
  apt-get update
  # libocct-visualization-dev holds NCollection_AliasedArray.hxx, which Poly_Triangulation.hxx
  # includes (Debian 7.6 packaging)
  apt-get install -y libocct-modeling-algorithms-dev libocct-modeling-data-dev libocct-foundation-dev \
    libocct-visualization-dev
fi
mkdir -p build/bench_data "$(dirname "$out")"
tool=build/bench_data/tessellate_brep
if [ ! -x "$tool" ] || [ benchmark/tessellate/tessellate_brep.cpp -nt "$tool" ]; then
  c++ -O2 -std=c++17 -I$occ benchmark/tessellate/tessellate_brep.cpp -o "$tool" \
    -lTKMesh -lTKTopAlgo -lTKBRep -lTKGeomAlgo -lTKGeomBase -lTKG3d -lTKG2d -lTKMath -lTKernel
fi
"$tool" "$brep" "$out" "${LINEAR_SHARE:-4e-7}" "${ANGULAR_RAD:-0.1}"
