# A conical wheelset on rigidly supported straight rails, released from a lateral offset at
# low speed: (b) the lateral motion has Klingel's kinematic wavelength 2 pi sqrt(r e0 / tan g);
# (c) Newton with the CTS converges quadratically; (d) the perturbation tangent gives the
# same history to the convergence tolerance.
source testlib.tcl
source conical_wheelset.tcl
set tanG 0.05; set r0 0.43; set V 5.0; set dt 0.004; set Rc 0.3
set axleLoad 1.0e5; set y0 2.0e-3

proc build {tangent {record ""}} {
  buildConicalWheelset $tangent 45 1e-4 20 [expr {$record eq "" ? "" : "-record $record.%TAG%"}]
}

proc run {tangent nSteps {record ""}} {
  global dt
  build $tangent $record
  set h {}; set its {}; set norms {}
  for {set i 0} {$i < $nSteps} {incr i} {
    if {[analyze 1 $dt] != 0} { error "step $i failed ($tangent)" }
    lappend h [nodeDisp 100 2]
    lappend its [testIter]
    if {$i == 0} { set norms [testNorms] }
  }
  return [list $h $its $norms]
}

lassign [run CTS 2000] h its norms
# (b) wavelength from the downward zero crossings of the lateral displacement
set crossings {}
for {set i 1} {$i < [llength $h]} {incr i} {
  set a [lindex $h [expr {$i-1}]]; set b [lindex $h $i]
  if {$a > 0 && $b <= 0} { lappend crossings [expr {($i - 1 + $a/($a-$b)) * $dt}] }
}
assertTrue "at least two periods" {[llength $crossings] >= 3}
set T [expr {([lindex $crossings end] - [lindex $crossings 0]) / ([llength $crossings] - 1)}]
set lambda [expr {$V * $T}]
# e0 and r from the centred contact (the crown contact sits where its slope is the cone's)
build CTS
set cp [eleResponse 11 contactPoint]
set r [lindex $cp 3]
set e0 [expr {0.75 + [lindex $cp 0]}]
set klingel [expr {2*acos(-1)*sqrt($r*$e0/$tanG)}]
puts "Klingel: wavelength $lambda m, closed form $klingel m (r $r, e0 $e0)"
assertClose "Klingel wavelength" $lambda $klingel 0.03

# (c) quadratic convergence of the CTS: each norm <= C * previous^2 once in the basin
puts "CTS unbalance norms of the first step after the release: $norms"
assertTrue "converges in a few iterations" {[llength $norms] <= 6}
set avg [expr {[tcl::mathop::+ {*}$its] / double([llength $its])}]
puts "CTS: average [format %.2f $avg] iterations per step"
# Above the round-off floor (~1e-9 of the axle load) every iteration gains at least three
# orders of magnitude and e_{k+1} <= C e_k^2 with C < 1/N: the quadratic rate of Newton.
set floor [expr {1e-9 * $axleLoad}]
set quad 0
for {set k 1} {$k < [llength $norms]} {incr k} {
  set e1 [lindex $norms [expr {$k-1}]]; set e2 [lindex $norms $k]
  if {$e2 > $floor} {
    assertTrue "superlinear ($e1 -> $e2)" {$e2 < 1e-3 * $e1}
    assertTrue "quadratic constant ($e1 -> $e2)" {$e2 < $e1 * $e1}
    incr quad
  }
}
assertTrue "a quadratic pair was checked" {$quad >= 1}
# ModifiedNewton on the same step converges only linearly: more iterations.
build CTS
algorithm ModifiedNewton
analyze 1 $dt
set modIters [testIter]
puts "first step: Newton/CTS [llength $norms] iterations, ModifiedNewton $modIters"
assertTrue "Newton needs fewer iterations than ModifiedNewton" {[llength $norms] < $modIters}

# (d) perturbation tangent: same history to the tolerance
lassign [run perturb 400] hp itsp
set maxd 0.0
for {set i 0} {$i < 400} {incr i} { set maxd [expr {max($maxd, abs([lindex $hp $i] - [lindex $h $i]))}] }
puts "CTS vs perturbation: max lateral difference $maxd m over 400 steps"
assertTrue "same history" {$maxd < 1e-9}
assertTrue "same iteration counts" {[tcl::mathop::+ {*}$itsp] <= [tcl::mathop::+ {*}[lrange $its 0 399]] + 40}

# BPTS sample recording: one sample per tangent evaluation, and it does not change the answer.
set rec $::outDir/wheelset_samples
lassign [run CTS 100 $rec] hr itsr
set maxr 0.0
for {set i 0} {$i < 100} {incr i} { set maxr [expr {max($maxr, abs([lindex $hr $i] - [lindex $h $i]))}] }
assertTrue "recording does not change the solution" {$maxr == 0.0}
set nS [lindex [eleResponse 11 samples] 0]
puts "recorded $nS samples in 100 steps ([tcl::mathop::+ {*}$itsr] iterations)"
assertTrue "one sample per iteration (static preload included)" {$nS == [tcl::mathop::+ {*}$itsr] + $::staticIters}
assertTrue "sample file written" {[file size $rec.11] > 36 + 8 * 471 * $nS - 1}
done
