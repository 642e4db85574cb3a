#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz", clang with address and undefined-behaviour
# sanitizers) and runs each for a bounded time: SITEWALK_FUZZ_SECONDS (default 20) each.
# A crash, a leak of the sanitizers' kind, an input slower than 10 s or over 2 GB fails the
# run; the input that did it is kept in build/fuzz/findings/<target>/ to reproduce with
#   build/fuzz/tests/fuzz/<target> build/fuzz/findings/<target>/crash-...
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${SITEWALK_FUZZ_SECONDS:-20}"
cd "$root"
"$root/scripts/build.sh" fuzz
bin="$root/build/fuzz/tests/fuzz"
findings="$root/build/fuzz/findings"
# The JSON import writes a whole inspection per input: in memory it runs several times faster.
if [[ -d /dev/shm && -w /dev/shm ]]; then export TMPDIR=/dev/shm; fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0
run() {  # run <target> [seed folders...]: new inputs go to a scratch corpus, seeds are only read
  local target="$1"; shift
  mkdir -p "$work/$target" "$findings/$target"
  echo "fuzz: $target for ${seconds} s"
  if ! "$bin/$target" "$work/$target" "$@" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="$findings/$target/" -print_final_stats=1 >"$work/$target.log" 2>&1; then
    tail -n 40 "$work/$target.log" >&2
    echo "fuzz: $target FAILED; the input is in $findings/$target/" >&2
    failed=1
  else
    grep -E '^stat::number_of_executed_units' "$work/$target.log" | sed "s/^/fuzz: $target /" || true
  fi
}
run point_cloud2_fuzz
run json_import_fuzz "$root/tests/fuzz/corpus/json_import"
run scene_fuzz "$root/resources/scenes"
exit "$failed"
