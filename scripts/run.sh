#!/usr/bin/env bash
# Installs what is missing, builds, and starts the SiteWalk console on the simulated site.
# Arguments are passed to the program; SITEWALK_PRESET picks the build (default: dev).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${SITEWALK_PRESET:-dev}"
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
