#!/usr/bin/env bash
# The cost of a step of a train once it runs (issue 32's "8 cars ≤ 10 ms a step", docs/vehicle.md
# §8): examples/vehicle/train.tcl CARS SPEED CTS whole:N1 and whole:N2 (the whole crossing's
# layout), the transient's wall time from each summary line, and (wall2 − wall1) / (N2 − N1).
# The difference leaves out what every run pays once — the linear part's factorisation, the
# first gather of ~1 200 columns of A_lin⁻¹ — and the first N1 steps, in which each wheel still
# meets rail nodes whose columns were never solved (until it reaches where the wheel ahead of it
# started; ~10 m between an ML95 car's bogies). Each algorithm (train.tcl's -algorithm) in turn,
# `repeats` times alternately; every figure and the median are printed. Newton runs as the
# example's defaults were until 2026-12-25 (0.1 N, the extrapolated predictor), ModifiedNewton
# with the example's defaults now (-reformRatio 0.3, 0.01 N, the averaged predictor).
#
#   bench/train_steady.sh ?wrisees=build/wrisees? ?cars=8? ?speed=30? ?N1=400? ?N2=800? ?repeats=3? ?outDir?
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=${1:-$root/build/wrisees}
cars=${2:-8}
speed=${3:-30}
n1=${4:-400}
n2=${5:-800}
repeats=${6:-3}
out=${7:-results/train_steady}
[ -x "$exe" ] || { echo "train_steady: no interpreter at '$exe'" >&2; exit 2; }
[ "$n2" -gt "$n1" ] 2>/dev/null || { echo "train_steady: N2 must be an integer above N1 (got $n1, $n2)" >&2; exit 2; }
mkdir -p "$out"
wallOf() {  # algorithm steps -> the transient's wall time (s) from train.tcl's summary line
  local log="$out/train_$1_$2.log"
  local opts="-algorithm $1"
  [ "$1" = Newton ] && opts="-algorithm Newton -tolerance 0.1 -predictor extrapolated"
  "$exe" "$root/examples/vehicle/train.tcl" "$cars" "$speed" CTS "whole:$2" "$out/run" "" "" "$opts" > "$log" 2>&1 ||
    { echo "train_steady: $1, $2 steps failed ($log)" >&2; exit 1; }
  local w
  w=$(sed -n 's/^train (CTS): .* wall time \([0-9.]*\) s .*/\1/p' "$log" | tail -1)
  [ -n "$w" ] || { echo "train_steady: no summary line in $log" >&2; exit 1; }
  echo "$w"
}
printf '%-15s %10s %10s %14s\n' algorithm "wall N1" "wall N2" "ms a step"
for alg in Newton ModifiedNewton; do : > "$out/$alg.ms"; done
for ((i = 0; i < repeats; ++i)); do
  for alg in Newton ModifiedNewton; do
    w1=$(wallOf "$alg" "$n1") || exit 1
    w2=$(wallOf "$alg" "$n2") || exit 1
    ms=$(awk -v a="$w1" -v b="$w2" -v n1="$n1" -v n2="$n2" 'BEGIN {printf "%.2f", 1e3 * (b - a) / (n2 - n1)}')
    echo "$ms" >> "$out/$alg.ms"
    printf '%-15s %10s %10s %14s\n' "$alg" "$w1" "$w2" "$ms"
  done
done
for alg in Newton ModifiedNewton; do
  med=$(sort -g "$out/$alg.ms" | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
  printf '%-15s median %s ms a step (%d cars, %s m/s, steps %d..%d)\n' "$alg" "$med" "$cars" "$speed" "$n1" "$n2"
done
