#!/usr/bin/env bash
# The study's throughput with one and two jobs, side by side in one run (docs/study.md):
# the same rows (HSLM-A1 and A10 at 10 speeds, whole crossings) first with --jobs 1, then 2.
#   bench/study_throughput.sh [outDir]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/study_throughput}
rm -rf "$out"
mkdir -p "$out"
for j in 1 2; do
  t0=$(date +%s.%N)
  examples/study/en1991_2/study --jobs $j --trains "HSLM-A1 HSLM-A10" --speeds 300 345 5 --out "$out/jobs$j" > "$out/jobs$j.log" 2>&1 || true
  t1=$(date +%s.%N)
  rows=$(find "$out/jobs$j" -name done | wc -l)
  w=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  echo "jobs $j: $rows rows in $w s"
  eval "w$j=$w"
done
awk -v a="$w1" -v b="$w2" 'BEGIN { printf "throughput ratio (2 jobs / 1 job): %.2f\n", a / b }'
cmp -s "$out/jobs1/envelope.tsv" "$out/jobs2/envelope.tsv" && echo "envelopes identical" || echo "ENVELOPES DIFFER"
