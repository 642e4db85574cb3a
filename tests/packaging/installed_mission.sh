#!/usr/bin/env bash
# Installs the build into a temporary prefix, moves nothing else, checks that only sitewalk and
# sitewalk-cli were installed, and runs the installed CLI with the source tree out of reach: it
# must find resources and regulations in the prefix.
set -euo pipefail
build="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
# The package carries the console and the CLI only: the benchmarks (sitewalk-bench) and the
# test programs stay in the build tree.
for bin in "$tmp/prefix/bin"/*; do
  case "$(basename "$bin")" in
    sitewalk | sitewalk-cli) ;;
    *) echo "installed a program the package must not carry: $bin" >&2; exit 1 ;;
  esac
done
[[ -x "$tmp/prefix/bin/sitewalk-cli" ]] || { echo "sitewalk-cli not installed" >&2; exit 1; }
unset SITEWALK_DATA_DIR
cli="$tmp/prefix/bin/sitewalk-cli"
data=$("$cli" paths --json | sed -n 's/.*"data_dir": *"\([^"]*\)".*/\1/p')
echo "installed data dir: $data"
[[ "$data" == "$tmp/prefix/share/sitewalk" ]] || { echo "data dir is not the prefix's: $data" >&2; exit 1; }
[[ -d "$data/regulations/osha-1926" && -d "$data/resources/scenes" ]] || { echo "data not installed" >&2; exit 1; }
cd "$tmp"
# 40 simulated seconds are enough to show that the installed program finds its scenes and
# writes an inspection; the walk stops at the limit, which the CLI reports with exit code 1.
rc=0
HOME="$tmp/home" "$cli" mission --scene A --no-ai --speedup 0 --max-seconds 40 --out "$tmp/insp" >"$tmp/mission.log" 2>&1 || rc=$?
cat "$tmp/mission.log"
if [[ $rc -ne 0 ]] && ! { [[ $rc -eq 1 ]] && grep -q "time limit reached" "$tmp/mission.log"; }; then
  echo "the installed mission failed (exit code $rc)" >&2; exit 1
fi
HOME="$tmp/home" "$cli" info "$tmp/insp" --json | tee "$tmp/info.json"
grep -q '"integrity": "ok"' "$tmp/info.json"
frames=$(sed -n 's/.*"frames": *\([0-9]*\).*/\1/p' "$tmp/info.json")
[[ "$frames" -gt 0 ]] || { echo "the installed mission captured no frames" >&2; exit 1; }
echo "installed mission captured $frames frames"
