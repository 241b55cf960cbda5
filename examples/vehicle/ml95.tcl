# The ML95 trailer vehicle crossing the seven-span bridge (Gu et al. 2022, Section 3.4,
# Tables 3, 5, 6): car body, two bogies, four wheelsets, 8 WRI elements, Newmark-Newton.
#
#   wrisees examples/vehicle/ml95.tcl ?speed? ?tangent? ?nSteps? ?outDir? ?options?
#   OpenSees examples/vehicle/ml95.tcl ...   (the same script with WRI.so on LD_LIBRARY_PATH:
#            docs/opensees-plugin.md; the wrisees-only statistics, -predictor and -reformRatio
#            are left out)
#
# speed    m/s (default 30; the paper runs 30 and 50), 0.05 to 150 (below ~1 m/s every step
#          needs the line-search retry: the creep law saturates within tiny slips)
# tangent  CTS (default) | perturb | BP | auto
# nSteps   transient steps of 1 ms (default 3000, the paper's); "crossing": until the leading
#          wheelset is 3 m before the bridge end
# outDir   recorder output (default results/ml95_<speed>_<tangent>)
# options  a list of option/value pairs:
#   -mu 0.3               friction coefficient (the published example uses 0.25)
#   -misalignment 1e-3    the static lateral offset of every wheelset [m], released at t = 0
#   -profiles {wheelFile railFile}  a user's own wheel and rail point files (e.g. the published
#                         example's ML95 wheel and UIC50 rail, four columns `index y z flag` in
#                         metres); the rail is then canted 1:20 (-cant) and the rail file's z
#                         read from the rail top (-railFileDatum top). Default S1002 / UIC60 1:40.
#   -cant n               rail inclination 1:n with -profiles (default 20; an error without them)
#   -bp prefix            networks for tangent BP: prefix.left and prefix.right serve every
#                         left / right wheel (the paper's reuse of the wheelset's networks),
#                         or prefix.w<k>.left|right per wheelset if those files exist;
#                         with auto: the prefix the trained networks are written to
#   -record prefix        record BPTS samples of every wheel to prefix.w<k>.left|right
#   -fallback n|off       BP: redo a step with the CTS after n BP iterations (default 25)
#   -wri {options}        more WRI options for all 8 wheels (e.g. {-creep kalker}); not those the
#                         script sets (-v, -mu, -tangent, ...: give them as its arguments)
#   -irregularity prefix  rail irregularity files prefix.left and prefix.right (rows x z y in m,
#                         e.g. from trackIrregularity; docs/irregularity.md), covering every
#                         station of the run
#   -predictor kept       Newmark's predictor: kept (U of the last step, as OpenSees),
#                         extrapolated or averaged (docs/fe-core.md §4; same converged steps,
#                         fewer iterations)
#   -algorithm Newton     the transient's algorithm: Newton (the paper's) or ModifiedNewton (the
#                         tangent formed once a step); with CTS or perturb
#   -reformRatio 0        ModifiedNewton's -reformRatio (wrisees': the tangent formed again within
#                         a step after an iteration that contracts by less; 0: never)
#   -tolerance 0.1        the transient's NormUnbalance [N] (the paper's; train.tcl uses 0.01)
#                         (e.g. "-algorithm ModifiedNewton -reformRatio 0.3 -predictor averaged",
#                         train.tcl's algorithm: docs/vehicle.md §8)
#   -ySecondary 1.0       lateral semi-spacing of the secondary spring-dampers [m]
#   -opsSystem WRIUmfPack  in OpenSees (WRI.so, docs/opensees-plugin.md): the transient's system
#   -railElement 0.6      rail element length [m], 0.2 to 2.0: also the fastener spacing (one per
#                         rail node); below 0.2 m the static stage's 1 mN tolerance is under the
#                         round-off floor of the model's residual (1.4 mN at 0.1 m), above 2 m the
#                         rail's cubic shape functions make most steps need a line search
#
# Model (values and their sources in docs/vehicle.md):
#  * Bridge and track: examples/bridge/seven_span_model.tcl (Tables 1-2; Table 6's rail E and
#    Iz misprints read as Table 1's values).
#  * Car body 11 160 kg, Ixx/Iyy/Izz 14 952.9 / 225 365.4 / 224 994.9 kg m^2, CG 1.849 m above
#    the rail top; bogie frames 1 982 kg, 1 398.5 / 2 667 / 2 667 kg m^2, CG 0.46 m; lumped
#    masses with rotational inertia; bogie centres at the car centre +-5.55 m (11.1 m pivots),
#    axles at the bogie centre +-1.05 m (2.1 m wheelbase). Total 18 856 kg.
#  * Wheelsets as in examples/wheelset/wheelset.tcl (Table 3: 933 kg, 461.4 / 61.6 / 461.4 kg m^2,
#    R0 0.43 m, wheel nodes at +-0.7523 m, an elastic steel axle), the longitudinal DOF fixed:
#    the speed is prescribed through the moving contact stations.
#  * Assumption: one primary spring-damper per axle box (8), at the axle journal
#    (x_axle, +-0.90 m, R0), a zeroLength between a node tied rigidly to the wheelset centre and
#    one tied rigidly to the bogie-frame CG; Table 5's k_I / c_I per spring-damper, x y z.
#  * Assumption: one secondary spring-damper per bogie side (4), at (x_bogie, +-1.0 m, 0.80 m
#    above the rail top), tied rigidly to the bogie-frame CG and the car-body CG; Table 5's
#    k_II / c_II. No anti-yaw dampers, bump stops or anti-roll bar (not in Table 5).
#  * Assumption: no gravity stiffness of the suspension (the links are linear, small rotations).
#  * Wheel-rail: S1002 / UIC60 1:40 unless -profiles, Polach creep, mu 0.3, E 2.06e11,
#    nu 0.296; wheel centres r0 above the rail top, seated by the element's contact datum.
#  * Static stage: gravity (g = 9.81) and, on every wheelset centre, a lateral sp of
#    +misalignment (its reaction is the lateral force of the paper) with the spin held; all
#    released at the start of the transient (the paper; the published example ramps its preload
#    out over 0.02-0.2 s instead). No irregularity (the paper).
#  * Newmark gamma 0.5, beta 0.25, dt 0.001 s, Newton, NormUnbalance 0.1 N (static 1e-3 N; the
#    defaults of -algorithm and -tolerance).
#  * Wheelset 1 is the leading one; "left" is the +y wheel.
source [file join [file dirname [info script]] ml95_model.tcl]
source [file join [file dirname [info script]] .. bridge seven_span_model.tcl]
source [file join [file dirname [info script]] .. common transient_driver.tcl]

proc ml95Fail {msg} { error "ml95.tcl: $msg" }
# (not expr's ?: — it would evaluate a NaN argument and fail with a bare "domain error")
set speed 30.0
if {$argc > 0} { set speed [lindex $argv 0] }
set tangent [expr {$argc > 1 ? [lindex $argv 1] : "CTS"}]
set nSteps  [expr {$argc > 2 ? [lindex $argv 2] : 3000}]
set outDir  [expr {$argc > 3 ? [lindex $argv 3] : ""}]
set opts    [expr {$argc > 4 ? [lindex $argv 4] : {}}]
if {$argc > 5} { ml95Fail "at most 5 arguments (speed tangent nSteps outDir options), got $argc" }

# --- every option is checked before anything is built ---
if {![isFiniteNumber $speed] || $speed < 0.05 || $speed > 150} {
  ml95Fail "speed must be a number of m/s in \[0.05, 150\], got '$speed'"
}
if {$outDir eq ""} { set outDir "results/ml95_[expr {int($speed)}]_$tangent" }
if {$tangent ni {CTS perturb BP auto}} {
  ml95Fail "tangent must be CTS, perturb, BP or auto, got '$tangent'"
}
if {$nSteps ne "crossing" && (![string is integer -strict $nSteps] || $nSteps < 1)} {
  ml95Fail "nSteps must be a positive integer or 'crossing', got '$nSteps'"
}
if {[llength $opts] % 2} { ml95Fail "options must be option/value pairs, got '$opts'" }
array set o {-mu 0.3 -misalignment 1.0e-3 -profiles {} -cant 20 -bp {} -record {} -fallback 25
             -wri {} -ySecondary 1.0 -railElement 0.6 -irregularity {} -predictor kept
             -opsSystem WRIUmfPack -algorithm Newton -reformRatio 0 -tolerance 0.1}
set given {}
foreach {k v} $opts {
  if {![info exists o($k)]} {
    ml95Fail "unknown option '$k' (expected one of [join [lsort [array names o]] {, }])"
  }
  if {$k in $given} { ml95Fail "$k is given twice" }
  lappend given $k
  set o($k) $v
}
proc ml95Number {name lo hi} {
  upvar o o
  set v $o($name)
  if {![isFiniteNumber $v] || $v < $lo || $v > $hi} {
    ml95Fail "$name must be a number in \[$lo, $hi\], got '$v'"
  }
}
ml95Number -mu 0.01 1.0
ml95Number -misalignment -0.01 0.01
ml95Number -ySecondary 0.2 1.5
ml95Number -railElement 0.2 2.0
if {"-cant" in $given && $o(-profiles) eq ""} { ml95Fail "-cant applies with -profiles (the built-in UIC60 is inclined 1:40)" }
# -wri must not contradict the script's own arguments (it used to roll the wheels at -wri's -v
# while the console and run_info said the speed argument).
foreach {w by} {-v "the speed argument" -mu "-mu" -tangent "the tangent argument" -creep "the script (polach)"
                -E "the script" -nu "the script" -side "the model" -rail "the model" -r0 "the model"
                -bp "-bp" -record "-record" -fallback "-fallback" -irregularity "-irregularity"
                -wheel "-profiles" -railProfile "-profiles" -cant "-cant" -railFileDatum "-profiles"} {
  if {$w in $o(-wri)} { ml95Fail "-wri: $w is set by $by; give it there" }
}
if {$o(-fallback) ne "off" && (![string is integer -strict $o(-fallback)] || $o(-fallback) < 1)} {
  ml95Fail "-fallback must be a positive number of iterations or 'off', got '$o(-fallback)'"
}
set profileOptions {}
if {$o(-profiles) ne ""} {
  if {[llength $o(-profiles)] != 2} { ml95Fail "-profiles needs {wheelFile railFile}, got '$o(-profiles)'" }
  foreach f $o(-profiles) {
    if {![file isfile $f] || ![file readable $f]} { ml95Fail "-profiles: cannot read '$f'" }
  }
  ml95Number -cant 5 1000
  set profileOptions [list -wheel file [lindex $o(-profiles) 0] -railProfile file [lindex $o(-profiles) 1] \
      -cant $o(-cant) -railFileDatum top]
}
# network file of wheelset w, side s
proc ml95Network {w side} {
  global o
  set own $o(-bp).w$w.$side
  return [expr {[file isfile $own] ? $own : "$o(-bp).$side"}]
}
if {$tangent eq "BP"} {
  if {$o(-bp) eq ""} { ml95Fail "tangent BP needs -bp prefix (networks prefix.left, prefix.right)" }
  foreach w {1 2 3 4} { foreach side {left right} {
    set f [ml95Network $w $side]
    if {![file isfile $f]} { ml95Fail "-bp: network file '$f' does not exist" }
  } }
} elseif {$tangent eq "auto" && $o(-bp) eq ""} {
  ml95Fail "tangent auto needs -bp prefix (where the trained networks are written)"
} elseif {$o(-bp) ne "" && $tangent ni {BP auto}} {
  ml95Fail "-bp is for tangent BP or auto, not $tangent"
}
if {$o(-record) ne "" && $tangent in {BP auto}} {
  ml95Fail "-record needs a reference tangent (CTS or perturb), not $tangent"
}
set algorithmWords [transientAlgorithm ml95Fail $o(-predictor) $o(-algorithm) $o(-reformRatio) $o(-tolerance)]
set inOpenSees [expr {[info commands analysisStats] eq ""}]
if {$inOpenSees && $o(-predictor) ne "kept"} { ml95Fail "-predictor $o(-predictor) is wrisees' (OpenSees' Newmark keeps U)" }
if {$inOpenSees && $o(-reformRatio) > 0} { ml95Fail "-reformRatio is wrisees' (OpenSees' ModifiedNewton has none)" }
# The BP tangent's fallback and the paper's Tables 7-8 are Newton's: other algorithms with CTS or perturb only
if {$o(-algorithm) ne "Newton" && $tangent ni {CTS perturb}} { ml95Fail "-algorithm $o(-algorithm) is for tangent CTS or perturb (BP and auto run Newton), got $tangent" }
if {$o(-irregularity) ne ""} {
  foreach side {left right} {
    if {![file isfile $o(-irregularity).$side]} { ml95Fail "-irregularity: cannot read '$o(-irregularity).$side'" }
  }
}
set ::ml95::ySecondary $o(-ySecondary)

# --- model ---
wipe
buildSevenSpan $o(-railElement)
set x0 3.0; set g 9.81
set bridgeLength [expr {$nSpan * $Ls}]
if {$nSteps eq "crossing"} {
  set nSteps [expr {int(floor(($bridgeLength - 3.0 - ($x0 + 13.2)) / $speed / 0.001))}]
}
set travel [expr {$nSteps * 0.001 * $speed}]
if {$x0 + 13.2 + $travel > $bridgeLength - 0.5} {
  ml95Fail "$nSteps steps at $speed m/s carry the leading wheelset [format %.1f [expr {$x0 + 13.2 + $travel}]] m, past the bridge end ([format %.1f $bridgeLength] m); at most [expr {int(floor(($bridgeLength - 0.5 - $x0 - 13.2) / $speed / 0.001))}] steps"
}
file mkdir $outDir
set wriCommon [list -v $speed -E 2.06e11 -nu 0.296 -mu $o(-mu) -creep polach -tangent $tangent \
    {*}$profileOptions {*}$o(-wri)]
if {$tangent eq "BP" && $o(-fallback) ne "off"} { lappend wriCommon -fallback $o(-fallback) }
# WRI.so's fast layout when the transient's system can follow it (docs/opensees-plugin.md §4)
if {$inOpenSees && $o(-opsSystem) ne "UmfPack" && [lsearch -exact $o(-wri) -connect] < 0} { lappend wriCommon -connect window }
if {$tangent eq "auto"} { lappend wriCommon -fallback $o(-fallback) }
# per-wheel BPTS files (each element has its own -bp / -record)
proc ml95WheelOptions {w side} {
  global tangent o
  set r {}
  if {$tangent eq "BP"} { lappend r -bp [ml95Network $w $side] }
  if {$tangent eq "auto"} { lappend r -bp $o(-bp).w$w.$side }
  if {$o(-record) ne ""} { lappend r -record $o(-record).w$w.$side }
  if {$o(-irregularity) ne ""} { lappend r -irregularity $o(-irregularity).$side }
  return $r
}
buildML95 $x0 $zRail [list $leftRail $rightRail] $wriCommon ml95WheelOptions
puts "ml95: [llength [getNodeTags]] nodes, [llength [getEleTags]] elements, vehicle [format %.1f $ml95(mass)] kg, V = $speed m/s, $nSteps steps"

# --- static stage ---
timeSeries Linear 1
pattern Plain 1 1 { ml95Gravity $g }
pattern Plain 2 1 {
  foreach c $ml95(centres) { sp $c 2 $o(-misalignment); sp $c 5 0.0 }
}
constraints Transformation; numberer RCM; system UmfPack
test NormUnbalance 1.0e-3 30; algorithm Newton; integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { ml95Fail "the static stage (gravity and misalignment) did not converge" }
reactions
set weight [expr {$ml95(mass) * $g}]
set sumQ 0.0; set loads {}
foreach e $ml95(wri) {
  set Q [lindex [eleResponse $e globalForce] 2]
  set sumQ [expr {$sumQ + $Q}]
  lappend loads [format %.1f $Q]
}
set ml95(staticLoads) $loads
puts "ml95: static wheel loads (N, L1 R1 L2 R2 L3 R3 L4 R4): $loads"
puts "ml95: sum of wheel loads [format %.3f $sumQ] N, vehicle weight [format %.3f $weight] N, relative difference [format %.2e [expr {($sumQ - $weight) / $weight}]]"
set lat {}
foreach c $ml95(centres) { lappend lat [format %.1f [nodeReaction $c 2]] }
puts "ml95: static lateral forces holding the [format %g [expr {$o(-misalignment) * 1e3}]] mm misalignment (N, wheelsets 1-4): $lat"
# what the safety report (examples/vehicle/safety_report.tcl) needs besides the recorders
set fh [open $outDir/run_info.tcl w]
puts $fh [list speed $speed mu $o(-mu) staticLoads $loads wheels {L1 R1 L2 R2 L3 R3 L4 R4} \
    flangeAngle [eleResponse [lindex $ml95(wri) 0] flangeAngle] dt 0.001 \
    irregularity $o(-irregularity) tangent $tangent]
close $fh
loadConst -time 0.0
remove loadPattern 2
wipeAnalysis

# --- transient ---
set ws1 [lindex $ml95(centres) 0]
recorder Node -file $outDir/wheelset1_left_disp.out -precision 12 -time -node [expr {$ws1 + 1}] -dof 2 3 disp
recorder Node -file $outDir/wheelsets_lateral.out -precision 12 -time -node {*}$ml95(centres) -dof 2 disp
recorder Node -file $outDir/car_disp.out -precision 12 -time -node $ml95(car) -dof 2 3 4 5 6 disp
recorder Node -file $outDir/car_accel.out -precision 12 -time -node $ml95(car) -dof 2 3 accel
recorder Node -file $outDir/bogies_disp.out -precision 12 -time -node {*}$ml95(bogies) -dof 2 3 disp
recorder Element -file $outDir/QP.out -precision 10 -time -ele {*}$ml95(wri) QP
recorder Element -file $outDir/contact.out -precision 10 -time -ele {*}$ml95(wri) contactForce
recorder Element -file $outDir/wheel_force.out -precision 10 -time -ele {*}$ml95(wri) globalForce
recorder Node -file $outDir/deck_accel.out -precision 10 -time -node {*}$midNodes -dof 3 accel
constraints Transformation; numberer RCM
if {$inOpenSees} { system $o(-opsSystem) } else { system SparseGeneral }
set maxIter [expr {$tangent in {BP auto} ? 60 : 20}]
test NormUnbalance $o(-tolerance) $maxIter; algorithm {*}$algorithmWords
if {$inOpenSees} { integrator Newmark 0.5 0.25 } else { integrator Newmark 0.5 0.25 -predictor $o(-predictor) }
analysis Transient
# (the algorithm is given again after a line-search retry: the driver restores the run's own)
set result [runTransient $nSteps 0.001 $outDir/unbalance_norms.out "ml95 ($tangent, $speed m/s)" $ml95(wri) linesearch $algorithmWords]
dict with result {}
puts "ml95 ($tangent, $speed m/s): $done steps, $iters iterations, [format %.2f [expr {double($iters)/max(1,$done)}]] per step, $retries steps retried with a line search, $substepped sub-stepped, wall time [format %.1f $wall] s[expr {$failed ? " -- step $failed did not converge" : ""}]"
if {$inOpenSees} {
  puts "ml95: at t = [getTime] s: wheelset 1 left wheel lateral [format %.4e [nodeDisp [expr {$ws1 + 1}] 2]] m, car body lateral [format %.4e [nodeDisp $ml95(car) 2]] m"
  set fs [open $outDir/run_summary.tcl w]
  puts $fs [dict create interpreter OpenSees tangent $tangent speed $speed steps $done requested $nSteps \
      iterations $iters retries $retries substepped $substepped failedStep $failed wall $wall]
  close $fs
  if {$failed} { exit 2 }
  return
}
set st [analysisStats]
set bpF 0; set bpN 0; set bpD 0; set train 0.0
foreach e $ml95(wri) {
  set bp [eleResponse $e bpStats]
  set bpF [expr {$bpF + int([lindex $bp 0])}]; set bpN [expr {$bpN + int([lindex $bp 1])}]
  set bpD [expr {$bpD + int([lindex $bp 5])}]
  set train [expr {$train + [lindex $bp 4]}]
}
puts "ml95: steps redone with the CTS [dict get $st fallbackSteps] (abandoned iterations [dict get $st abandonedIterations]), BP tangent formations $bpN (all wheels), CTS formations outside the networks' domain $bpD, training [format %.1f $train] s"
puts "ml95: at t = [getTime %.3f] s: wheelset 1 left wheel lateral [format %.4e [nodeDisp [expr {$ws1 + 1}] 2]] m, car body lateral [format %.4e [nodeDisp $ml95(car) 2]] m"
# The run in machine-readable form, for the regression report (a Tcl dict).
set fs [open $outDir/run_summary.tcl w]
puts $fs [dict create tangent $tangent speed $speed steps $done requested $nSteps iterations $iters \
    algorithm $algorithmWords tolerance $o(-tolerance) predictor $o(-predictor) \
    retries $retries substepped $substepped failedStep $failed wall $wall \
    fallbackSteps [dict get $st fallbackSteps] abandonedIterations [dict get $st abandonedIterations] \
    bpForms $bpN domainForms $bpD training $train elementSeconds [dict get $st elementSeconds] \
    residualSeconds [dict get $st residualSeconds] tangentSeconds [dict get $st tangentSeconds] \
    solveSeconds [dict get $st solveSeconds] commitSeconds [dict get $st commitSeconds] \
    blockSeconds [dict get $st blockSeconds] columnSeconds [dict get $st columnSeconds] \
    capacitanceSeconds [dict get $st capacitanceSeconds] lowRankFormations [dict get $st lowRankFormations]]
close $fs
puts "ml95: time in element state [format %.2f [dict get $st elementSeconds]] s, residual [format %.2f [dict get $st residualSeconds]] s, tangent + factorisation [format %.2f [dict get $st tangentSeconds]] s (element tangents [format %.2f [dict get $st blockSeconds]], columns of A_lin^-1 [format %.2f [dict get $st columnSeconds]], capacitance [format %.2f [dict get $st capacitanceSeconds]]), solves [format %.2f [dict get $st solveSeconds]] s, commit + recorders [format %.2f [dict get $st commitSeconds]] s; low-rank formations [dict get $st lowRankFormations] on [dict get $st lowRankEquations] equations (capacitance order [dict get $st capacitanceSize]), linear-part factorisations [dict get $st linearFactorizations]"
if {$failed} { exit 2 }
