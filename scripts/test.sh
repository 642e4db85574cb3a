#!/usr/bin/env bash
# Installs what is missing, builds, runs every test (GUI tests under Xvfb), then builds the
# fuzz targets and runs each for a bounded time (scripts/fuzz.sh). Arguments go to ctest.
# SITEWALK_PRESET picks the build (default: ci, warnings are errors).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${SITEWALK_PRESET:-ci}"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$preset"
cd "$root"
jobs="$(nproc)"
status=0
if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset "$preset" -j "$jobs" "$@" || status=$?
else
  ctest --preset "$preset" -j "$jobs" "$@" || status=$?
fi
# A chosen subset of the tests (arguments for ctest) runs without the fuzzers.
if [[ $# -eq 0 ]]; then
  "$root/scripts/fuzz.sh" || status=1
fi
exit "$status"
