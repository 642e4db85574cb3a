#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (GUI tests under Xvfb).
# SITEWALK_PRESET picks the build (default: ci, warnings are errors).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${SITEWALK_PRESET:-ci}"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$preset"
cd "$root"
jobs="$(nproc)"
if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
  exec xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset "$preset" -j "$jobs" "$@"
fi
exec ctest --preset "$preset" -j "$jobs" "$@"
