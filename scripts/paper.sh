#!/usr/bin/env bash
# The main job: the paper's Table 2 optimisation and section 6 comparison as CSV, and its
# figures (Figs. 11-15 and the objective landscape) as PNG, written to OUTDIR (default: out).
# Builds the CLI (release) and installs the Python package with matplotlib into .venv.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
mkdir -p "$out"

# From cold the builds take about 2.5 min on 2 cores and the job 40 s; a second run about 1 min
# (benchmarks/build.md).
echo "== Building qvm-cli (release; about 2 min from cold)"
cargo build --release -p qvm-cli
echo "== Installing the Python package into .venv (the extension reuses the CLI's compiled core)"
python3 -m venv .venv
.venv/bin/pip install --disable-pip-version-check --progress-bar off ".[plot]"

echo "== Table 2 (qvm-cli optimize --alpha 5)"
target/release/qvm-cli optimize --alpha 5 | tee "$out/optimize.csv"
echo "== Section 6 comparison (qvm-cli compare)"
target/release/qvm-cli compare > "$out/compare_cli.csv"
echo "$out/compare_cli.csv"
echo "== Every control law against the clairvoyant optimum (qvm-cli controllers)"
target/release/qvm-cli controllers > "$out/controllers_cli.csv"
echo "$out/controllers_cli.csv"
echo "== The half car: both axles' gains tuned, and section 6 at the seat and the wheels"
target/release/qvm-cli optimize --model half-car | tee "$out/half_car_optimize.csv"
target/release/qvm-cli compare --model half-car > "$out/half_car_compare.csv"
echo "$out/half_car_compare.csv"
echo "== Sine verification (qvm-cli verify)"
target/release/qvm-cli verify | tee "$out/verify.csv"
echo "== Figures and tables"
MPLBACKEND=Agg .venv/bin/python -m qvm_rs.figures "$out"
