#!/usr/bin/env bash
# The interactive tool's page and browser test: Node.js/npm and Debian's Chromium (apt), then
# three.js and playwright-core (npm, versions pinned in tools/web/package-lock.json).
# Never fatal: without them the browser test is skipped with a loud message.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
missing=()
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
[ "${SP_WITH_BROWSER:-1}" = 1 ] && ! command -v chromium >/dev/null && missing+=(chromium)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup_web: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null \
    || echo "setup_web: *** could not install ${missing[*]} ***" >&2
fi
if command -v npm >/dev/null; then
  if [ ! -f tools/web/node_modules/three/build/three.module.js ] || [ ! -d tools/web/node_modules/playwright-core ]; then
    (cd tools/web && npm ci --no-audit --no-fund --loglevel=error) || echo "setup_web: *** npm ci failed ***" >&2
  fi
fi
