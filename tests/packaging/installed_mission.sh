#!/usr/bin/env bash
# Installs the build into a temporary prefix, moves nothing else, and runs the installed CLI
# with the source tree out of reach: it must find resources and regulations in the prefix.
set -euo pipefail
build="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
unset SITEWALK_DATA_DIR
cli="$tmp/prefix/bin/sitewalk-cli"
data=$("$cli" paths --json | sed -n 's/.*"data_dir": *"\([^"]*\)".*/\1/p')
echo "installed data dir: $data"
[[ "$data" == "$tmp/prefix/share/sitewalk" ]] || { echo "data dir is not the prefix's: $data" >&2; exit 1; }
[[ -d "$data/regulations/osha-1926" && -d "$data/resources/scenes" ]] || { echo "data not installed" >&2; exit 1; }
cd "$tmp"
HOME="$tmp/home" "$cli" mission --scene A --no-ai --speedup 50 --out "$tmp/insp"
HOME="$tmp/home" "$cli" info "$tmp/insp" --json | tee "$tmp/info.json"
grep -q '"integrity": "ok"' "$tmp/info.json"
frames=$(sed -n 's/.*"frames": *\([0-9]*\).*/\1/p' "$tmp/info.json")
[[ "$frames" -gt 0 ]] || { echo "the installed mission captured no frames" >&2; exit 1; }
echo "installed mission captured $frames frames"
