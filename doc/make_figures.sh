#!/usr/bin/env bash
# Regenerates doc/fig/ with our own tools: the histogram SVG from `surface_partitioning
# histogram`, and renders of the interactive page in headless Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh >/dev/null
./scripts/setup_web.sh
tool=build/bin/surface_partitioning
$tool histogram examples/data/plate_holes.off --patch 1 --curvature mean -o doc/fig/plate_holes_patch1_mean_histogram.svg
node doc/render_figures.mjs "$tool" doc/fig
