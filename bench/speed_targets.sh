#!/usr/bin/env bash
# Issue 32's speed targets side by side, one run each on this machine, with where the time goes
# (docs/vehicle.md §8): the ML95 vehicle as `ml95.tcl 30 CTS 3000` runs by default (target: the
# whole process in ≤ 3 s) and eight ML95 cars over the whole crossing at 30 and 50 m/s with
# train.tcl's defaults (target: ≤ 10 ms a step, set-up included). Prints a Markdown table and
# writes it with the runs' logs to outDir. `quick`: the trains' first 1 500 steps only.
# One run of this script gives comparable figures (the machines are noisy: ~10 %).
#
#   bench/speed_targets.sh ?wrisees=build/wrisees? ?outDir=results/speed_targets? ?full|quick?
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=${1:-$root/build/wrisees}
out=${2:-results/speed_targets}
mode=${3:-full}
case "$mode" in
  full) trainSteps=whole ;;
  quick) trainSteps=whole:1500 ;;
  *) echo "speed_targets: mode must be full or quick, got '$mode'" >&2; exit 2 ;;
esac
mkdir -p "$out"
# name | target | the figure compared with it (process: whole-process seconds; step: ms a step) | command
runs=(
  "ML95, 3000 steps (ml95.tcl's defaults)|≤ 3 s for the process|process|$root/examples/vehicle/ml95.tcl 30 CTS 3000 $out/ml95"
  "8 ML95 cars, 30 m/s, $trainSteps|≤ 10 ms a step|step|$root/examples/vehicle/train.tcl 8 30 CTS $trainSteps $out/train8_30"
  "8 ML95 cars, 50 m/s, $trainSteps|≤ 10 ms a step|step|$root/examples/vehicle/train.tcl 8 50 CTS $trainSteps $out/train8_50"
)
table="$out/speed_targets.md"
{
  echo "| run | target | process (s) | ms a step | met | element state | residual | element tangents | columns of A_lin⁻¹ | capacitance | solves | commit + recorders |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
} > "$table"
k=0
for r in "${runs[@]}"; do
  IFS='|' read -r name target kind cmd <<< "$r"
  k=$((k + 1))
  log="$out/run$k.log"
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086  # the command's words are split on purpose
  "$exe" $cmd > "$log" 2>&1 || { echo "speed_targets: '$name' failed ($log)" >&2; exit 1; }
  t1=$(date +%s.%N)
  wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.2f", b - a}')
  steps=$(sed -n 's/^[a-z0-9]* ([A-Za-z]*[^)]*): \([0-9]*\) steps, .*/\1/p' "$log" | tail -1)
  times=$(grep ': time in element state' "$log" | tail -1)
  if [ -z "$steps" ] || [ -z "$times" ]; then echo "speed_targets: no summary lines in $log" >&2; exit 1; fi
  # "time in element state A s, residual B s, tangent + factorisation C s (element tangents D,
  # columns of A_lin^-1 E, capacitance F), solves G s, commit + recorders H s"
  parts=$(echo "$times" | sed -n 's/.*element state \([0-9.]*\) s, residual \([0-9.]*\) s, tangent + factorisation [0-9.]* s (element tangents \([0-9.]*\), columns of A_lin^-1 \([0-9.]*\), capacitance \([0-9.]*\)), solves \([0-9.]*\) s, commit + recorders \([0-9.]*\) s.*/\1 \2 \3 \4 \5 \6 \7/p')
  [ -n "$parts" ] || { echo "speed_targets: the time line of $log has another form" >&2; exit 1; }
  read -r el res tan col cap sol com <<< "$parts"
  ms=$(awk -v w="$wall" -v n="$steps" 'BEGIN {printf "%.1f", 1e3 * w / n}')
  if [ "$kind" = process ]; then met=$(awk -v w="$wall" 'BEGIN {print (w <= 3.0) ? "yes" : "no"}')
  elif [ "$mode" = quick ]; then met="— (quick: the set-up weighs on 1 500 steps)"
  else met=$(awk -v m="$ms" 'BEGIN {print (m <= 10.0) ? "yes" : "no"}'); fi
  echo "| $name | $target | $wall | $ms | $met | $el | $res | $tan | $col | $cap | $sol | $com |" >> "$table"
done
cat "$table"
