#!/usr/bin/env bash
# Records the golden CLI outputs of crates/qvm-cli/tests/golden/cases.txt with the current build.
# Run only when an output is meant to change, and say why in the commit.
set -euo pipefail
cd "$(dirname "$0")/../crates/qvm-cli"
cargo build -q --release -p qvm-cli
bin="$PWD/../../target/release/qvm-cli"
dir=tests/golden
grep -v '^#' "$dir/cases.txt" | while IFS=: read -r name args; do
  [ -n "$name" ] || continue
  args="${args# }"
  if [[ "$args" == report* ]]; then
    # The report's markdown, without the line that repeats the command (it holds a path).
    tmp=$(mktemp -d)
    # shellcheck disable=SC2086
    "$bin" $args --out "$tmp/report.md" 2>/dev/null
    grep -v 'qvm-cli report' "$tmp/report.md" >"$dir/$name.md"
    rm -r "$tmp"
    continue
  fi
  # shellcheck disable=SC2086
  "$bin" $args >"$dir/$name.csv" 2>"$dir/$name.err" || { echo "$name failed" >&2; exit 1; }
  if [[ "$args" == *--stats* ]]; then mv "$dir/$name.err" "$dir/$name.stderr"; else rm "$dir/$name.err"; fi
done
