# A single ML95 wheelset running over the seven-span bridge (Gu et al. 2022, Sections
# 3.2-3.3, Table 3): Newmark-Newton with the WRI element's own tangent.
#
#   wrisees examples/wheelset/wheelset.tcl ?tangent? ?nSteps? ?outDir? ?railElementLength? ?extra? ?options? ?systemOptions? ?misalignment?
#   OpenSees examples/wheelset/wheelset.tcl ...   (the same script, with WRI.so on LD_LIBRARY_PATH:
#            docs/opensees-plugin.md; wrisees-only commands and options are skipped there)
#
# tangent  CTS (default) | perturb | perturbForward | BP | auto
# nSteps   transient steps of 1 ms (default 3000, the paper's)
# outDir   recorder output (default results/wheelset_<tangent>)
# extra    with tangent BP: the prefix of the network files (<prefix>.left, <prefix>.right);
#          with auto: the prefix the trained networks are written to;
#          otherwise a prefix for BPTS sample files recorded at every iteration
# options  more WRI options for both wheels, e.g. "-fallback 25" (BP) or
#          "-trainAfter 1000 -train {-inputs 37}" (auto); "-mu 0.25" replaces the example's 0.3
# systemOptions  options of the transient's `system SparseGeneral`, e.g. -fullFactor to
#          refactorise the whole matrix every iteration instead of the low-rank update
#          (docs/fe-core.md §5b; same iterates, for comparison); "-numberer Plain" in the
#          list changes the equation numbering (round-off only: a sensitivity probe);
#          "-predictor extrapolated" starts each Newmark step from U + dt V (docs/fe-core.md §4:
#          the same steps in fewer iterations; default kept, as OpenSees and the paper);
#          "-retry substep" retries a failed step in sub-steps without the line search first
#          (for comparisons with OpenSees, whose line search differs: docs/opensees-plugin.md);
#          "-opsSystem name" is the transient's system in OpenSees (default WRIUmfPack, the
#          plugin's; UmfPack needs the WRI option -connect segments: docs/opensees-plugin.md §4)
# misalignment  initial lateral offset of the wheelset [m] (default 1.0e-3, the paper's)
#
# Model reading (beyond the bridge, see examples/bridge/seven_span.tcl):
#  * Table 3: M_w = 933 kg, J_xx / J_yy / J_zz = 461.4 / 61.6 / 461.4 kg m^2 (roll, spin,
#    yaw), R0 = 0.43 m, W_r = 1.505 m (rail nodes at y = +-0.7525), W_w = 1.5046 m (wheel nodes
#    at y = +-0.7523), E = 2.06e11, nu = 0.296. Two wheel nodes and an axle-centre node, joined
#    by an elastic axle (steel, 0.2 m solid). 407.7 kg on each wheel node gives exactly
#    J_xx = J_zz = 2 * 407.7 * 0.7523^2 = 461.4 kg m^2; the remaining 117.6 kg and the spin
#    inertia J_yy = 61.6 sit on the centre node. (Massless wheel nodes would make Newmark's
#    accelerations of those DOFs saw-tooth every step.)
#  * Profiles S1002 / UIC60 1:40 (the paper's "UIC50" is not available, see docs), Polach creep,
#    mu = 0.3; rail nodes on the running surface (-railTop 0).
#  * The wheelset runs at V = 20 m/s: its longitudinal DOF is fixed (the speed is prescribed
#    through the moving contact station). Static stage: gravity of the wheelset, the lateral
#    1 mm misalignment imposed by an sp (its reaction is the lateral force of the paper),
#    yaw and spin held; all three are released at the start of the transient.
#  * Newmark gamma 0.5, beta 0.25, dt 0.001 s, algorithm Newton, test NormUnbalance 0.1 N.
set tangent [expr {$argc > 0 ? [lindex $argv 0] : "CTS"}]
set nSteps  [expr {$argc > 1 ? [lindex $argv 1] : 3000}]
set outDir  [expr {$argc > 2 ? [lindex $argv 2] : "results/wheelset_$tangent"}]
set le0     [expr {$argc > 3 ? [lindex $argv 3] : 0.6}]
set extra   [expr {$argc > 4 ? [lindex $argv 4] : ""}]
set more    [expr {$argc > 5 ? [lindex $argv 5] : ""}]
set sysOpts [expr {$argc > 6 ? [lindex $argv 6] : ""}]
set misalignment [expr {$argc > 7 ? [lindex $argv 7] : 1.0e-3}]
if {![string is double -strict $misalignment] || abs($misalignment) > 0.02} {
  error "wheelset: misalignment must be a number of metres within +-0.02, got '$misalignment'"
}
# The example's own words in systemOptions are taken out; the rest go to `system`.
proc takeOption {listVar name default} {
  upvar 1 $listVar opts
  if {[set k [lsearch -exact $opts $name]] < 0} { return $default }
  set value [lindex $opts [expr {$k + 1}]]
  set opts [lreplace $opts $k [expr {$k + 1}]]
  return $value
}
set numberer [takeOption sysOpts -numberer RCM]
set predictor [takeOption sysOpts -predictor kept]
set retry [takeOption sysOpts -retry linesearch]
# OpenSees only: the transient's system there (docs/opensees-plugin.md §4 compares them)
set opsSystem [takeOption sysOpts -opsSystem WRIUmfPack]
# In OpenSees (the WRI.so plugin) the wrisees-only statistics and options are left out, and
# the transient uses -opsSystem (OpenSees' SparseGeneral is SuperLU without a fill-reducing
# ordering: hours here).
set inOpenSees [expr {[info commands analysisStats] eq ""}]
# WRI.so's fast layout when the transient's system can follow it (docs/opensees-plugin.md §4)
if {$inOpenSees && $opsSystem ne "UmfPack" && [lsearch -exact $more -connect] < 0} { lappend more -connect window }
file mkdir $outDir

source [file join [file dirname [info script]] .. bridge seven_span_model.tcl]
source [file join [file dirname [info script]] .. common transient_driver.tcl]
wipe
buildSevenSpan $le0

set V 20.0; set r0 0.43; set x0 3.0; set yw 0.7523; set g 9.81
# Nominal height: wheel centres r0 above the rail nodes (the rail top). The WRI element's
# default vertical datum (-datum contact, docs/wri-element.md) takes that position as just
# touching; centred, S1002 on UIC60 1:40 would otherwise leave a 0.09 mm gap.
set zw [expr {$zRail + $r0}]
node 100 $x0 0.0 $zw -mass 117.6 117.6 117.6 0.0 61.6 0.0
node 101 $x0 $yw $zw -mass 407.7 407.7 407.7 0.0 0.0 0.0
node 102 $x0 [expr {-$yw}] $zw -mass 407.7 407.7 407.7 0.0 0.0 0.0
geomTransf Linear 90 0 0 1
element elasticBeamColumn 90001 100 101 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 90
element elasticBeamColumn 90002 100 102 0.0314 2.06e11 7.9e10 1.57e-4 7.85e-5 7.85e-5 90
# The friction coefficient is the example's (0.3) unless options give their own -mu (the
# element refuses an option given twice).
set mu [takeOption more -mu 0.3]
proc extraOptions {side} {
  global tangent extra more
  set o $more
  if {$extra eq ""} { return $o }
  if {$tangent eq "BP" || $tangent eq "auto"} { return [list -bp $extra.$side {*}$o] }
  return [list -record $extra.$side {*}$o]
}
element WRI 90011 101 -rail {*}$leftRail -v $V -side left -r0 $r0 -E 2.06e11 -nu 0.296 -mu $mu \
    -creep polach -tangent $tangent {*}[extraOptions left]
element WRI 90012 102 -rail {*}$rightRail -v $V -side right -r0 $r0 -E 2.06e11 -nu 0.296 -mu $mu \
    -creep polach -tangent $tangent {*}[extraOptions right]
fix 100 1 0 0 0 0 0

# --- static stage ---
timeSeries Linear 1
pattern Plain 1 1 {
  load 100 0 0 [expr {-117.6 * $g}] 0 0 0
  load 101 0 0 [expr {-407.7 * $g}] 0 0 0
  load 102 0 0 [expr {-407.7 * $g}] 0 0 0
}
pattern Plain 2 1 { sp 100 2 $misalignment; sp 100 5 0.0; sp 100 6 0.0 }
constraints Transformation; numberer RCM; system UmfPack {*}$sysOpts
test NormUnbalance 0.1 30; algorithm Newton; integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { error "wheelset: static preload failed" }
reactions
puts "wheelset: static lateral force for the [format %g [expr {$misalignment * 1e3}]] mm misalignment [format %.1f [nodeReaction 100 2]] N, wheel loads [format %.1f [lindex [eleResponse 90011 contactForce] 0]] / [format %.1f [lindex [eleResponse 90012 contactForce] 0]] N"
loadConst -time 0.0
remove loadPattern 2
wipeAnalysis

# --- transient ---
recorder Node -file $outDir/left_wheel_disp.out -precision 12 -time -node 101 -dof 2 3 disp
recorder Node -file $outDir/left_wheel_accel.out -precision 12 -time -node 101 -dof 2 3 accel
recorder Element -file $outDir/contact_left.out -time -ele 90011 contactForce
recorder Element -file $outDir/contact_right.out -time -ele 90012 contactForce
recorder Element -file $outDir/creepage_left.out -time -ele 90011 creepage
# KLU; the linear part is factorised once and the WRI blocks enter by a low-rank update.
constraints Transformation; numberer $numberer
if {$inOpenSees} { system $opsSystem {*}$sysOpts } else { system SparseGeneral {*}$sysOpts }
# The BP tangent is an approximation: Newton converges linearly near the end, so allow more.
set maxIter [expr {$tangent in {BP auto} ? 60 : 20}]
test NormUnbalance 0.1 $maxIter; algorithm Newton
if {$predictor eq "kept"} { integrator Newmark 0.5 0.25 } else { integrator Newmark 0.5 0.25 -predictor $predictor }
analysis Transient
# Newton as in the paper; a step where Newton cycles is retried with a line search, then in
# 2, 4 and 8 sub-steps (examples/common/transient_driver.tcl; recorders then also write the
# sub-step times, the report compares at the 1 ms times). A step that none of them converges
# ends the run: no tolerance is relaxed to get past it.
set result [runTransient $nSteps 0.001 $outDir/unbalance_norms.out "wheelset ($tangent)" {90011 90012} $retry]
dict with result {}
puts "wheelset ($tangent): $done steps, $iters iterations, [format %.2f [expr {double($iters)/max(1,$done)}]] per step, $retries steps retried with a line search, wall time [format %.1f $wall] s[expr {$failed ? " -- step $failed did not converge" : ""}]"
set bp [eleResponse 90011 bpStats]
set training [format %.1f [expr {[lindex $bp 4] + [lindex [eleResponse 90012 bpStats] 4]}]]
if {$inOpenSees} {
  # WRI.so's element layout: the rail segments the left wheel's element spans at the end and
  # how often OpenSees rebuilt its system to move them (docs/opensees-plugin.md §4)
  lassign [eleResponse 90011 window] w0 w1 moves
  puts "wheelset: WRI 90011 spans rail segments [expr {int($w0)}]..[expr {int($w1)}], window moved [expr {int($moves)}] times"
  # OpenSees cannot redo a step itself: the plugin's fallback switches tangent inside a step.
  set fallbacks [expr {int([lindex $bp 0])}]; set abandoned 0
  puts "wheelset: steps finished with the CTS after BP $fallbacks (left wheel), BP tangent formations [expr {int([lindex $bp 1])}] (left wheel), training $training s"
} else {
  set st [analysisStats]
  set fallbacks [dict get $st fallbackSteps]; set abandoned [dict get $st abandonedIterations]
  puts "wheelset: steps redone with the CTS $fallbacks (their abandoned iterations $abandoned), BP tangent formations [expr {int([lindex $bp 1])}] (left wheel), CTS formations outside the network's domain [expr {int([lindex $bp 5])}] (left wheel), training $training s"
}
# The run in machine-readable form, for the regression reports (a Tcl dict).
set fs [open $outDir/run_summary.tcl w]
puts $fs [dict create interpreter [expr {$inOpenSees ? "OpenSees" : "wrisees"}] tangent $tangent \
    steps $done requested $nSteps iterations $iters retries $retries substepped $substepped \
    failedStep $failed wall $wall fallbackSteps $fallbacks abandonedIterations $abandoned \
    bpForms [expr {int([lindex $bp 1])}] domainForms [expr {int([lindex $bp 5])}] training $training]
close $fs
puts "wheelset: steps sub-stepped $substepped"
puts "wheelset: left wheel lateral displacement at t = [format %.3f [getTime]] s: [format %.4e [nodeDisp 101 2]] m"
if {$inOpenSees} { return }
set st [analysisStats]
puts "wheelset: time in element state [format %.2f [dict get $st elementSeconds]] s, residual [format %.2f [dict get $st residualSeconds]] s, tangent + factorisation [format %.2f [dict get $st tangentSeconds]] s, solves [format %.2f [dict get $st solveSeconds]] s, commit + recorders [format %.2f [dict get $st commitSeconds]] s; full factorisations [dict get $st factorizations], low-rank formations [dict get $st lowRankFormations] on [dict get $st lowRankEquations] equations (capacitance order [dict get $st capacitanceSize]), linear-part factorisations [dict get $st linearFactorizations], columns solved [dict get $st columnSolves]"
