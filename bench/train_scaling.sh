#!/usr/bin/env bash
# Cost per step of a train of N ML95 cars against N (docs/vehicle.md §6, issue 32's "no faster
# than linearly from 1 to 16 cars"): examples/vehicle/train.tcl N 30 CTS whole:steps, N = 1 2 4 8
# 16 (the whole crossing's layout, so that 16 cars — longer than the bridge — fit: the train
# starts on the approach rails), one run each, the loop's ms a step from its summary line and the
# ratio to N times one car's.
# One run of this script gives the comparable figures (the machines are noisy).
#
# The example's defaults (ModifiedNewton -reformRatio 0.3, 0.01 N, the averaged predictor, since
# 2026-12-25); options (train.tcl's eighth argument) e.g. "-algorithm Newton -tolerance 0.1
# -predictor extrapolated" for the earlier ones, "-predictor kept" for OpenSees' predictor.
#
# layout "grown" (default): each train on its own whole-crossing model, whose approach rails are
# the train's length + 8 m (the model grows with the train: 2326 nodes for one car, 6127 for
# 16); "fixed": every train on the sixteen-car model (train.tcl -approach), so that only the
# number of cars changes.
#
#   bench/train_scaling.sh ?wrisees=build/wrisees? ?steps=100? ?outDir=results/train_scaling? ?options? ?layout=grown|fixed?
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=${1:-$root/build/wrisees}
steps=${2:-100}
out=${3:-results/train_scaling}
opts=${4:-}
layout=${5:-grown}
case "$layout" in
  grown) ;;
  fixed)
    # the sixteen-car train's approach, by the proc train.tcl's whole layout uses
    probe=$(mktemp --suffix=.tcl)
    cat > "$probe" <<TCL
source [file join {$root} examples common vehicle.tcl]
set v [readVehicle [file join {$root} examples vehicles ml95.vehicle]]
puts [wholeCrossingApproach \$v 16]
TCL
    approach=$("$exe" "$probe" 2>&1 | tail -1)
    rm -f "$probe"
    [[ "$approach" =~ ^[0-9.]+$ ]] || { echo "train_scaling: could not read the sixteen-car approach ($approach)" >&2; exit 1; }
    opts="$opts -approach $approach"
    ;;
  *) echo "train_scaling: layout must be grown or fixed, got '$layout'" >&2; exit 2 ;;
esac
mkdir -p "$out"
printf '%5s %6s %12s %14s %12s\n' cars WRI "ms a step" "per car (ms)" "vs N x 1 car"
one=""
for n in 1 2 4 8 16; do
  log="$out/train_$n.log"
  "$exe" "$root/examples/vehicle/train.tcl" "$n" 30 CTS "whole:$steps" "$out/train_$n" "" "" "$opts" > "$log" 2>&1 ||
    { echo "train_scaling: $n cars failed ($log)" >&2; exit 1; }
  ms=$(sed -n 's/.*wall time [0-9.]* s (\([0-9.]*\) ms a step).*/\1/p' "$log" | tail -1)
  [ -n "$ms" ] || { echo "train_scaling: no summary line in $log" >&2; exit 1; }
  [ -n "$one" ] || one=$ms
  awk -v n="$n" -v ms="$ms" -v one="$one" \
    'BEGIN {printf "%5d %6d %12.2f %14.2f %12.2f\n", n, 8 * n, ms, ms / n, ms / (n * one)}'
done
