#!/usr/bin/env bash
# Configures (once) and builds one preset: scripts/build.sh [preset] [extra cmake --build args]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${1:-dev}"; shift || true
cd "$root"
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
if [[ ! -f "build/$preset/CMakeCache.txt" ]]; then
  cmake --preset "$preset" >/dev/null
fi
cmake --build --preset "$preset" "$@"
