#!/bin/sh
# `sitewalk-cli --version` names the commit the binary was built from (read at build
# time, so a rebuild after a new commit reports the new one). Args: <cli> <source dir>.
set -eu
cli=$1 src=$2
expected=$(git -C "$src" rev-parse --short=10 HEAD 2>/dev/null || echo unknown)
out=$("$cli" --version)
case "$out" in
  *"($expected)"* | *"($expected-modified)"*) echo "ok: $out" ;;
  *) echo "sitewalk-cli --version says '$out', but the source tree is at $expected" >&2; exit 1 ;;
esac
