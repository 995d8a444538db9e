#!/usr/bin/env bash
# RHS evaluations of runs on the MR damper against passive's, on the paper's double bump at
# the default tolerance (counts, not seconds: the same on any machine).
#   bash benchmarks/mr_damper.sh [path/to/qvm-cli]
set -euo pipefail
cli=${1:-target/release/qvm-cli}
base=$("$cli" simulate --system passive --stats 2>&1 >/dev/null | grep -oE 'nfev=[0-9]+' | cut -d= -f2)
echo "run,nfev,ratio_to_passive"
for args in "--system passive" \
  "--system passive --mr-damper bouc-wen" \
  "--system passive --mr-damper bouc-wen --mr-voltage 2.25" \
  "--system passive --mr-damper tanh" \
  "--system passive --mr-damper tanh --mr-voltage 2.25" \
  "--system semi-active" \
  "--system semi-active --mr-damper bouc-wen" \
  "--system semi-active --mr-damper tanh" \
  "--system semi-active --law skyhook-on-off --mr-damper bouc-wen" \
  "--system semi-active --law skyhook-on-off --mr-damper tanh" \
  "--system semi-active --law groundhook-on-off --mr-damper tanh --sample-rate 1000" \
  "--system passive --method rodas4" \
  "--system passive --mr-damper bouc-wen --method rodas4" \
  "--system passive --mr-damper bouc-wen --mr-voltage 2.25 --method rodas4" \
  "--system semi-active --mr-damper bouc-wen --method rodas4" \
  "--system semi-active --mr-damper tanh --method rodas4"; do
  n=$("$cli" simulate $args --stats 2>&1 >/dev/null | grep -oE 'nfev=[0-9]+' | cut -d= -f2)
  echo "\"$args\",$n,$(python3 -c "print(f'{$n/$base:.1f}')")"
done
