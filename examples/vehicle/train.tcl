# A train of ML95 cars over the seven-span bridge through the WRI element (docs/vehicle.md §5):
# N cars from the vehicle file examples/vehicles/ml95.vehicle, placed by buildTrain (no
# couplers), the static stage and the transient of examples/vehicle/ml95.tcl, and for every car
# an output folder in ml95.tcl's form, so that the safety verdict of every wheel and car is
# `examples/vehicle/safety_report.tcl outDir/carK`.
#
#   wrisees examples/vehicle/train.tcl ?cars? ?speed? ?tangent? ?nSteps|crossing|whole|whole:n? ?outDir? ?vehicleFile? ?coupler? ?options?
#
# cars      number of cars (default 8: 32 wheelsets, 64 WRI elements)
# speed     m/s (default 30)
# tangent   CTS (default) | perturb
# nSteps    steps of 1 ms; `crossing` (default): the train starts on the bridge and runs as long
#           as its leading wheelset stays 3 m before the bridge's end; `whole`: the rails run on
#           beyond both abutments (buildSevenSpan's approaches) and the train runs from 5 m
#           before the bridge until its last wheelset is 5 m past it (it enters and leaves);
#           `whole:n`: that layout for n steps only (timing a train longer than the bridge)
# outDir    default results/train_<cars>_<speed>_<tangent>
# vehicleFile  default (or "") examples/vehicles/ml95.vehicle (every car the same)
# coupler   default none; {k {kx ky kz} c {cx cy cz} h height}: spring-dampers between
#           consecutive car bodies (buildTrain, docs/vehicle.md §6)
# options   option/value pairs:
#   The defaults (since 2026-12-25, docs/vehicle.md §8): ModifiedNewton with -reformRatio 0.3,
#   tolerance 0.01 N, the averaged predictor — 4-6x closer to the converged steps than Newton at
#   the paper's 0.1 N and 0.76x its time over a whole crossing at 30 m/s (0.91x at 50 m/s). For
#   the earlier defaults give
#   "-algorithm Newton -tolerance 0.1 -predictor extrapolated".
#   -predictor averaged  Newmark's predictor (docs/fe-core.md §4): averaged (U_n + dt V_n +
#             dt^2 (A_n + A_{n-1})/4), extrapolated (U_n + dt V_n) or kept (OpenSees' own, U of
#             the last step, which examples/vehicle/ml95.tcl keeps for the paper's protocol);
#             the same converged steps from different starts: ~3 / 4 / 10 iterations a step
#             with the default algorithm at 30 m/s
#   -algorithm ModifiedNewton  (default: the tangent formed once a step, and again within it
#             after an iteration that contracts by less than -reformRatio) or Newton (a tangent
#             every iteration)
#   -reformRatio 0.3  ModifiedNewton's (algorithm ModifiedNewton -reformRatio, docs/fe-core.md
#             §5); 0: never within a step (at 50 m/s one step in ~50 then needs the line-search
#             retry)
#   -tolerance 0.01  the unbalance norm [N] that ends a step's iterations (test NormUnbalance;
#             ml95.tcl and the paper use 0.1)
#   -approach m  with nSteps whole or whole:n, the rails' length beyond each abutment [m]
#             (default: the train's axle span + 8 m, just room for it to start and end off
#             the bridge); longer, to time trains of different lengths on one model
#             (bench/train_scaling.sh ... fixed)
source [file join [file dirname [info script]] .. common vehicle.tcl]
source [file join [file dirname [info script]] .. bridge seven_span_model.tcl]
source [file join [file dirname [info script]] .. common transient_driver.tcl]
proc trainFail {msg} { error "train.tcl: $msg" }
if {$argc > 8} { trainFail "at most 8 arguments (cars speed tangent nSteps outDir vehicleFile coupler options), got $argc" }
set cars [expr {$argc > 0 ? [lindex $argv 0] : 8}]
set speed 30.0
if {$argc > 1} { set speed [lindex $argv 1] }
set tangent [expr {$argc > 2 ? [lindex $argv 2] : "CTS"}]
set nSteps [expr {$argc > 3 ? [lindex $argv 3] : "crossing"}]
set outDir [expr {$argc > 4 ? [lindex $argv 4] : ""}]
set vehicle [expr {$argc > 5 && [lindex $argv 5] ne "" ? [lindex $argv 5] : [file join [file dirname [info script]] .. vehicles ml95.vehicle]}]
if {![string is integer -strict $cars] || $cars < 1 || $cars > 16} { trainFail "cars must be an integer in \[1, 16\], got '$cars'" }
if {![isFiniteNumber $speed] || $speed < 0.05 || $speed > 150} { trainFail "speed must be a number of m/s in \[0.05, 150\], got '$speed'" }
if {$tangent ni {CTS perturb}} { trainFail "tangent must be CTS or perturb, got '$tangent'" }
# whole:n — the whole crossing's layout (approach rails, the train before the bridge), n steps only:
# for timing a train longer than the bridge (bench/train_scaling.sh).
set wholeSteps ""
if {[regexp {^whole:(.*)$} $nSteps -> wholeSteps]} {
  if {![string is integer -strict $wholeSteps] || $wholeSteps < 1} {
    trainFail "nSteps whole:n needs a positive integer n, got '$nSteps'"
  }
  set nSteps whole
} elseif {$nSteps ni {crossing whole} && (![string is integer -strict $nSteps] || $nSteps < 1)} {
  trainFail "nSteps must be a positive integer, 'crossing', 'whole' or 'whole:n', got '$nSteps'"
}
set coupler [expr {$argc > 6 ? [lindex $argv 6] : ""}]
set opts [expr {$argc > 7 ? [lindex $argv 7] : {}}]
if {[llength $opts] % 2} { trainFail "options must be option/value pairs, got '$opts'" }
array set o {-predictor averaged -algorithm ModifiedNewton -tolerance 0.01 -reformRatio 0.3 -approach {}}
set given {}
foreach {k val} $opts {
  if {![info exists o($k)]} { trainFail "unknown option '$k' (expected one of [join [lsort [array names o]] {, }])" }
  if {$k in $given} { trainFail "$k is given twice" }
  lappend given $k
  set o($k) $val
}
# (the default -reformRatio 0.3 is ModifiedNewton's: off for Newton unless given)
if {$o(-algorithm) ne "ModifiedNewton" && "-reformRatio" ni $given} { set o(-reformRatio) 0 }
set algorithmWords [transientAlgorithm trainFail $o(-predictor) $o(-algorithm) $o(-reformRatio) $o(-tolerance)]
if {$o(-algorithm) ne "ModifiedNewton" && "-reformRatio" in $given} { trainFail "-reformRatio is ModifiedNewton's (give -algorithm ModifiedNewton)" }
if {$o(-approach) ne "" && (![isFiniteNumber $o(-approach)] || $o(-approach) <= 0)} { trainFail "-approach must be a positive length in m, got '$o(-approach)'" }
if {$o(-approach) ne "" && $nSteps ne "whole"} { trainFail "-approach is for nSteps whole or whole:n (the approach rails' layout), got nSteps '$nSteps'" }
set v [readVehicle $vehicle]   ;# a bad file fails here, before anything is built
if {$coupler ne ""} { set coupler [checkCoupler $coupler] }
if {$outDir eq ""} { set outDir "results/train_${cars}_[expr {int($speed)}]_$tangent" }

# --- model ---
wipe
set g 9.81; set dt 0.001
set trainSpan [trainAxleSpan $v $cars]
if {$nSteps eq "whole"} {
  set approach [wholeCrossingApproach $v $cars]
  if {$o(-approach) ne ""} {
    # (the least length in Tcl's shortest form, which reads back as the same number)
    if {$o(-approach) < $approach} { trainFail "-approach $o(-approach) m does not hold the train: at least [expr {$approach}] m (its axle span + 8 m)" }
    set approach $o(-approach)
  }
  buildSevenSpan 0.6 7 $approach
  set bridgeLength [expr {$nSpan * $Ls}]
  set x0 [expr {-$trainSpan - 5.0}]
  set nSteps [expr {int(ceil(($bridgeLength + 10.0 + $trainSpan) / $speed / $dt))}]
  if {$wholeSteps ne "" && $wholeSteps < $nSteps} { set nSteps $wholeSteps }
} else {
  buildSevenSpan 0.6
  set bridgeLength [expr {$nSpan * $Ls}]
  set x0 3.0
  set room [expr {$bridgeLength - 3.0 - ($x0 + $trainSpan)}]
  if {$room <= 0} { trainFail "$cars cars ([format %.1f $trainSpan] m of axles) do not fit on the [format %.1f $bridgeLength] m bridge" }
  if {$nSteps eq "crossing"} { set nSteps [expr {int(floor($room / $speed / $dt))}] }
  if {$nSteps < 1 || $nSteps * $dt * $speed > $room + 2.5} {
    trainFail "$nSteps steps at $speed m/s carry the leading wheelset past the bridge end; at most [expr {int(floor(($room + 2.5) / $speed / $dt))}] steps (or nSteps whole)"
  }
}
set mu 0.3
set wri [list -v $speed -E 2.06e11 -nu 0.296 -mu $mu -creep polach -tangent $tangent]
set train [buildTrain [lrepeat $cars $vehicle] $x0 $zRail [list $leftRail $rightRail] $wri {} $coupler]
set allWri {}; set allCentres {}
foreach car $train { lappend allWri {*}[dict get $car wri]; lappend allCentres {*}[dict get $car centres] }
puts "train: $cars cars[expr {$coupler eq "" ? "" : " coupled"}], [llength $allCentres] wheelsets, [llength $allWri] WRI elements, [llength [getNodeTags]] nodes, V = $speed m/s, $nSteps steps, Newmark predictor $o(-predictor), algorithm $algorithmWords, tolerance $o(-tolerance) N"

# --- static stage: gravity, 1 mm lateral misalignment of every wheelset, yaw held ---
# (a vehicle of plane vertical holds its wheelsets laterally: no misalignment, docs/vehicle.md §7)
set misalignment [expr {[dict get $v plane] eq "3d" ? 1.0e-3 : ""}]
if {[vehicleStaticStage $train 1.0e-3 $misalignment 30 $g] != 0} { trainFail "the static stage (gravity and misalignment) did not converge" }
set sumQ 0.0
foreach e $allWri { set sumQ [expr {$sumQ + [lindex [eleResponse $e globalForce] 2]}] }
set weight [expr {$cars * [vehicleMass $v] * $g}]
puts "train: sum of the static wheel loads [format %.3f $sumQ] N, the train's weight [format %.3f $weight] N"
# every car's folder in ml95.tcl's form (run_info.tcl and the recorders the safety report reads)
set k 0
foreach car $train {
  incr k
  set d $outDir/car$k
  file mkdir $d
  set loads [lmap e [dict get $car wri] {format %.1f [lindex [eleResponse $e globalForce] 2]}]
  set fh [open $d/run_info.tcl w]
  puts $fh [list speed $speed mu $mu staticLoads $loads wheels {L1 R1 L2 R2 L3 R3 L4 R4} \
      flangeAngle [eleResponse [lindex [dict get $car wri] 0] flangeAngle] dt $dt irregularity {} tangent $tangent \
      car $k cars $cars plane [dict get $v plane]]
  close $fh
}
vehicleStaticRelease

# --- transient ---
set k 0
foreach car $train {
  incr k
  set d $outDir/car$k
  set ws1 [lindex [dict get $car centres] 0]
  recorder Node -file $d/wheelset1_left_disp.out -precision 12 -time -node [expr {$ws1 + 1}] -dof 2 3 disp
  recorder Node -file $d/wheelsets_lateral.out -precision 12 -time -node {*}[dict get $car centres] -dof 2 disp
  recorder Node -file $d/car_disp.out -precision 12 -time -node [dict get $car car] -dof 2 3 4 5 6 disp
  recorder Node -file $d/car_accel.out -precision 12 -time -node [dict get $car car] -dof 2 3 accel
  recorder Node -file $d/bogies_disp.out -precision 12 -time -node {*}[dict get $car bogies] -dof 2 3 disp
  recorder Element -file $d/QP.out -precision 10 -time -ele {*}[dict get $car wri] QP
  recorder Element -file $d/contact.out -precision 10 -time -ele {*}[dict get $car wri] contactForce
  recorder Element -file $d/wheel_force.out -precision 10 -time -ele {*}[dict get $car wri] globalForce
  recorder Node -file $d/deck_accel.out -precision 10 -time -node {*}$midNodes -dof 3 accel
}
constraints Transformation; numberer RCM; system SparseGeneral
test NormUnbalance $o(-tolerance) 20; algorithm {*}$algorithmWords; integrator Newmark 0.5 0.25 -predictor $o(-predictor)
analysis Transient
set result [runTransient $nSteps $dt $outDir/unbalance_norms.out "train ($tangent, $cars cars, $speed m/s)" $allWri linesearch $algorithmWords]
dict with result {}
remove recorders
set st [analysisStats]
puts "train ($tangent): $done steps, $iters iterations, [format %.2f [expr {double($iters)/max(1,$done)}]] per step, $retries steps retried with a line search, $substepped sub-stepped, wall time [format %.1f $wall] s ([format %.1f [expr {1e3 * $wall / max(1,$done)}]] ms a step)[expr {$failed ? " -- step $failed did not converge" : ""}]"
puts "train: time in element state [format %.2f [dict get $st elementSeconds]] s, residual [format %.2f [dict get $st residualSeconds]] s, tangent + factorisation [format %.2f [dict get $st tangentSeconds]] s (element tangents [format %.2f [dict get $st blockSeconds]], columns of A_lin^-1 [format %.2f [dict get $st columnSeconds]], capacitance [format %.2f [dict get $st capacitanceSeconds]]), solves [format %.2f [dict get $st solveSeconds]] s, commit + recorders [format %.2f [dict get $st commitSeconds]] s; capacitance order [dict get $st capacitanceSize], hierarchical formations [dict get $st hierarchicalFormations]"
# the run's summary, last (the safety report reads a car folder's as "the run reached its end")
set summary [dict create cars $cars tangent $tangent predictor $o(-predictor) algorithm $o(-algorithm) reformRatio $o(-reformRatio) tolerance $o(-tolerance) speed $speed steps $done requested $nSteps iterations $iters \
    retries $retries substepped $substepped failedStep $failed wall $wall \
    elementSeconds [dict get $st elementSeconds] residualSeconds [dict get $st residualSeconds] \
    tangentSeconds [dict get $st tangentSeconds] solveSeconds [dict get $st solveSeconds] \
    commitSeconds [dict get $st commitSeconds] blockSeconds [dict get $st blockSeconds] \
    columnSeconds [dict get $st columnSeconds] capacitanceSeconds [dict get $st capacitanceSeconds]]
for {set k 1} {$k <= $cars} {incr k} {
  set fs [open $outDir/car$k/run_summary.tcl w]; puts $fs [dict merge $summary [dict create car $k]]; close $fs
}
set fs [open $outDir/run_summary.tcl w]; puts $fs $summary; close $fs
if {$failed} { exit 2 }
