#!/usr/bin/env bash
# Two builds of wrisees timed side by side on the regression examples (the wheelset, the ML95
# vehicle, eight cars, the seven-span moving load): the runs alternate old/new, `repeats` times,
# and the median and the minimum wall time of each are printed with the ratios new/old. For
# "within noise of before" after a refactor (docs/fe-core.md, "The mechanisms of the solve");
# the machines are noisy, so compare the ratios of one run of this script, not figures across
# runs — and a 10 % effect needs ~10 repeats to show (docs/vehicle.md §8).
#
#   bench/side_by_side.sh OLD_WRISEES NEW_WRISEES ?repeats=3? ?outDir?
set -uo pipefail
old=${1:?usage: side_by_side.sh OLD_WRISEES NEW_WRISEES ?repeats? ?outDir?}
new=${2:?usage: side_by_side.sh OLD_WRISEES NEW_WRISEES ?repeats? ?outDir?}
repeats=${3:-3}
out=${4:-results/side_by_side}
root=$(cd "$(dirname "$0")/.." && pwd)
runs=(
  "wheelset 3000 steps|$root/examples/wheelset/wheelset.tcl CTS 3000 @"
  "ML95 1000 steps|$root/examples/vehicle/ml95.tcl 30 CTS 1000 @"
  "8 cars 100 steps|$root/examples/vehicle/train.tcl 8 30 CTS 100 @"
  "seven-span moving load|$root/examples/bridge/seven_span.tcl 12410 0.6 @"
)
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
minimum() { sort -g | head -1; }
mkdir -p "$out"
printf '%-26s %10s %10s %8s %10s %10s %8s\n' run "old (s)" "new (s)" new/old "old min" "new min" new/old
for r in "${runs[@]}"; do
  name=${r%%|*}; cmd=${r#*|}
  : > "$out/old.times"; : > "$out/new.times"
  for ((i = 0; i < repeats; ++i)); do
    for side in old new; do
      exe=$old; [ "$side" = new ] && exe=$new
      d="$out/$side"; rm -rf "$d"; mkdir -p "$d"
      t0=$(date +%s.%N)
      eval "\"$exe\" ${cmd//@/\"$d\"}" > "$out/$side.log" 2>&1 || { echo "side_by_side: '$name' failed with $side ($out/$side.log)" >&2; exit 1; }
      t1=$(date +%s.%N)
      awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}' >> "$out/$side.times"
    done
  done
  to=$(median < "$out/old.times"); tn=$(median < "$out/new.times")
  mo=$(minimum < "$out/old.times"); mn=$(minimum < "$out/new.times")
  printf '%-26s %10.2f %10.2f %8.3f %10.2f %10.2f %8.3f\n' "$name" "$to" "$tn" \
    "$(awk -v a="$to" -v b="$tn" 'BEGIN {print b / a}')" "$mo" "$mn" "$(awk -v a="$mo" -v b="$mn" 'BEGIN {print b / a}')"
done
