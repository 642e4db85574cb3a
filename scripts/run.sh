#!/usr/bin/env bash
# Installs what is missing, builds, and starts the SiteWalk console on the simulated site.
# Arguments are passed to the program; SITEWALK_PRESET picks the build (default: the one
# scripts/test.sh made, ci, when it is there, so nothing is built twice; else dev).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
default_preset=dev
[[ -f "$root/build/ci/CMakeCache.txt" ]] && default_preset=ci
preset="${SITEWALK_PRESET:-$default_preset}"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$preset"
bin="$root/build/$preset/app"
if [[ -x "$bin/gui/sitewalk" && ( -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ) ]]; then
  exec "$bin/gui/sitewalk" "$@"
fi
echo "sitewalk: no display found; running the headless CLI on the simulated site instead" >&2
if [[ $# -eq 0 ]]; then
  set -- mission --scene A --no-ai --speedup 20 --out "${TMPDIR:-/tmp}/sitewalk-demo"
fi
exec "$bin/cli/sitewalk-cli" "$@"
