#!/usr/bin/env bash
# Instruction counts (valgrind's callgrind: repeatable, whatever else the machine does) of two
# qvm-cli builds on the same runs, side by side, as a markdown table.
#   bash benchmarks/instructions.sh OLD/qvm-cli NEW/qvm-cli
set -euo pipefail
old=$1 new=$2
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" >/dev/null 2>"$tmp" || true
  grep -o 'Collected : [0-9]*' "$tmp" | awk '{print $3}'
}
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
# The process start (clap, allocation) is in every count: subtract a run that stops after its
# first step (a failure, exit 1).
base_old=$(count "$old" objective --system passive --max-steps 1)
base_new=$(count "$new" objective --system passive --max-steps 1)
echo "| run | old | new | new / old |"
echo "|---|---|---|---|"
while IFS= read -r args; do
  # shellcheck disable=SC2086
  o=$(( $(count "$old" $args) - base_old ))
  # shellcheck disable=SC2086
  n=$(( $(count "$new" $args) - base_new ))
  awk -v a="$args" -v o="$o" -v n="$n" 'BEGIN { printf "| `%s` | %d | %d | %.3f |\n", a, o, n, n / o }'
done <<'RUNS'
simulate --system passive-linear --dt-out 4
simulate --system passive --dt-out 4
simulate --system active --dt-out 4
simulate --system semi-active --dt-out 4
simulate --system active --dt-out 0.001
simulate --system semi-active --dt-out 0.001
objective --system active
objective --system semi-active
landscape --bs-steps 10 --bu-steps 10 --threads 1
RUNS
