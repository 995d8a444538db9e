#!/usr/bin/env bash
# The paper's gain grid alone and in SIMD lanes: wall time side by side in one run, and
# callgrind's instruction counts (repeatable on a shared machine). Writes the tables to stdout;
# benchmarks/lanes.md keeps them with their reading.
#   bash benchmarks/lanes.sh [POINTS] [ROUNDS]
set -euo pipefail
points=${1:-10000} rounds=${2:-5}
cargo build -q --release -p qvm-core --example lanes_bench
bin=target/release/examples/lanes_bench
grep -o -w -m1 'avx512f' /proc/cpuinfo >/dev/null && echo "- CPU: AVX-512" || echo "- CPU: $(grep -o -w -m1 'avx2' /proc/cpuinfo || echo baseline) (no AVX-512)"
echo
echo "Wall time, one thread, $rounds rounds:"
echo
"$bin" table "$points" "$rounds"
echo
echo "Instructions (callgrind), 2500 points:"
echo
echo "| system | alone | 4 lanes | 8 lanes | 4 / alone | 8 / alone |"
echo "|---|---|---|---|---|---|"
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" one "$1" "$2" 2500 >/dev/null 2>"$tmp"
  grep -o 'Collected : [0-9]*' "$tmp" | awk '{print $3}'
}
for system in active passive semi-active; do
  a=$(count 1 $system) b=$(count 4 $system) c=$(count 8 $system)
  awk -v s=$system -v a=$a -v b=$b -v c=$c 'BEGIN { printf "| %s | %d | %d | %d | %.3f | %.3f |\n", s, a, b, c, b / a, c / a }'
done
