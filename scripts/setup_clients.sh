#!/usr/bin/env bash
# Test-only clients of our FE outputs: Gmsh's Python API, VTK's Python reader, CalculiX, meshio.
# Never fatal: without them test_fe_clients.py skips the missing client with a loud message.
set -uo pipefail
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
missing=()
for p in python3-gmsh python3-vtk9 calculix-ccx python3-meshio; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup_clients: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null \
    || echo "setup_clients: *** could not install ${missing[*]} ***" >&2
fi
exit 0
