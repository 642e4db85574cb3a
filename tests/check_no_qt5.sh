#!/usr/bin/env bash
# Fails when any given binary (or a library it loads) links Qt 5.
set -euo pipefail
[[ $# -gt 0 ]] || { echo "no binaries given" >&2; exit 1; }
status=0
for bin in "$@"; do
  [[ -x "$bin" ]] || { echo "missing binary: $bin" >&2; status=1; continue; }
  libs=$(ldd "$bin")
  echo "$libs" | grep -q 'libQt6Core' || { echo "$bin: does not link Qt 6 at all?" >&2; status=1; }
  if echo "$libs" | grep -q 'libQt5'; then
    echo "$bin loads Qt 5:" >&2
    echo "$libs" | grep libQt5 >&2
    status=1
  else
    echo "$bin: no libQt5 ($(echo "$libs" | wc -l) libraries)"
  fi
done
exit $status
