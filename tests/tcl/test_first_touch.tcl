# First touch (docs/contact-theory.md §3.2, docs/wri-element.md "Vertical datum"): a wheel placed
# at its nominal height converges under its static load with plain Newton, static and
# transient; the normal law is exact Hertz above the continuation's 0.5 um and the closed-form
# parabola below it; a wheel 1 mm off the rail is seated by the default datum, and with
# -datum nodes stops with a message naming the element and the gap.
source testlib.tcl
set E 2.06e11; set nu 0.3; set r0 0.45; set R 0.3

set CH [dict get [hertzCylinderOnCrown $r0 $R $E $nu] CH]  ;# testlib.tcl
set d0 0.5e-6

proc crownModel {P datum} {
  global E nu r0 R
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0.0 0.75 0.0; node 2 1.0 0.75 0.0
  node 10 0.4 0.75 $r0
  fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1; fix 10 1 1 0 1 1 1
  element WRI 1 10 -rail 1 2 -v 0 -side left -wheel conical 0.0 -railProfile circle $R -cant 0 \
      -r0 $r0 -E $E -nu $nu -creep none {*}$datum
  timeSeries Linear 1
  pattern Plain 1 1 [list load 10 0 0 [expr {-$P}] 0 0 0]
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance [expr {1e-9 * $P}] 30 0; algorithm Newton; integrator LoadControl 1.0
  analysis Static
}

# 1. Exact Hertz from 100 N up; below the continuation's approach the closed-form parabola
#    N = C_H (9/16) d0^-1/2 (delta + d0/3)^2. The wheel starts exactly touching (nominal
#    height on the crown): the first iteration has the continuation's stiffness, not zero.
foreach P {10.0 100.0 1.0e3 1.0e5} {
  crownModel $P {}
  assertTrue "crown, $P N: analyze from touching" {[analyze 1] == 0}
  set delta [expr {-[nodeDisp 10 3]}]
  set hertz [expr {pow($P/$CH, 2.0/3)}]
  if {$hertz >= $d0} {
    set want $hertz
  } else {
    set want [expr {sqrt($P / ($CH * 9.0/16) * sqrt($d0)) - $d0/3}]
  }
  puts "crown $P N: approach [format %.6e $delta] m, exact Hertz [format %.6e $hertz] m, law [format %.6e $want] m, [llength [testNorms]] iterations"
  assertClose "crown $P N: approach" $delta $want 1e-9
  assertClose "crown $P N: normal force" [lindex [eleResponse 1 contactForce] 0] $P 1e-9
  if {$P >= 100.0} { assertClose "crown $P N: exact Hertz (no trace of the continuation)" $delta $hertz 1e-9 }
  assertTrue "crown $P N: datum is zero on the crown" {abs([lindex [eleResponse 1 datum] 0]) < 1e-12}
}

# 2. S1002 on UIC60 1:40 at nominal height (wheel centre r0 above the rail top): the profile
#    pair leaves a ~0.09 mm gap, which -datum contact (default) takes as touching.
proc s1002Model {zWheel datum transient} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0.0 0.7525 0.0; node 2 2.0 0.7525 0.0
  node 10 0.25 0.7523 $zWheel -mass 500 500 500 0 0 0
  fix 1 1 1 1 1 1 1; fix 2 1 1 1 1 1 1; fix 10 1 1 0 1 1 1
  element WRI 1 10 -rail 1 2 -v 20 -side left -r0 0.43 -E 2.06e11 -nu 0.296 -mu 0.3 -creep polach {*}$datum
  timeSeries Linear 1
  pattern Plain 1 1 { load 10 0 0 -6.0e4 0 0 0 }
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance 0.1 30 0; algorithm Newton
  if {$transient} {
    integrator Newmark 0.5 0.25; analysis Transient
  } else {
    integrator LoadControl 1.0; analysis Static
  }
}
s1002Model 0.43 {} 0
assertTrue "S1002 nominal height, static: analyze" {[analyze 1] == 0}
set gap [lindex [eleResponse 1 datum] 0]
puts "S1002 nominal: datum shift [format %.4f [expr {$gap * 1e3}]] mm, [llength [testNorms]] Newton iterations, approach [format %.2f [expr {-[nodeDisp 10 3] * 1e6}]] um"
assertTrue "S1002 nominal: the datum closes a 0.05-0.15 mm gap" {$gap > 5e-5 && $gap < 1.5e-4}
assertClose "S1002 nominal: wheel load" [expr {[lindex [eleResponse 1 globalForce] 2]}] 6.0e4 1e-6
# Static: no rolling, hence no creep force although -v 20 is given.
assertClose "S1002 nominal: no longitudinal creep force in a static analysis" [lindex [eleResponse 1 contactForce] 1] 0.0 0 1e-12
assertTrue "S1002 nominal: plain Newton converges quickly" {[llength [testNorms]] <= 12}

s1002Model 0.43 {} 1
set ok 1
for {set i 0} {$i < 50} {incr i} { if {[analyze 1 1.0e-3] != 0} { set ok 0; break } }
assertTrue "S1002 nominal height, transient (load applied at once): 50 steps" {$ok}
# the patch forces on the rail (track axes) add up to minus the rail's force on the wheel, and
# Q / P from them is the element's QP (the safety report's inputs, docs/safety.md)
set pf [eleResponse 1 patchForce]
set gf [eleResponse 1 globalForce]
for {set i 0} {$i < 3} {incr i} {
  assertClose "patch forces sum, component $i" [expr {[lindex $pf $i] + [lindex $pf [expr {$i + 3}]]}] [expr {-[lindex $gf $i]}] 1e-9 1e-9
}
lassign [eleResponse 1 QP] qp P
# (Y towards the field side, +y for a left wheel; Q the load, the downward force on the rail)
assertClose "QP from the patch forces (left wheel: field side +y)" [expr {([lindex $pf 1] + [lindex $pf 4]) / -([lindex $pf 2] + [lindex $pf 5])}] $qp 1e-9 1e-12
assertTrue "S1002 transient: the wheel is on the rail" {[lindex [eleResponse 1 patches] 0] >= 1}
# every patch's geometry: 4 x 10 values; patch 1 matches contactPoint and contactForce, p0 is
# Hertz's 3N/(2 pi a b), the lead is zero for an unyawed wheel, unused patches are zeros
set cp [eleResponse 1 contactPatches]
assertTrue "contactPatches: 40 values" {[llength $cp] == 40}
lassign [eleResponse 1 contactPoint] sW uR ang
foreach got [lrange $cp 0 2] want [list $sW $uR $ang] name {s u angle} {
  assertClose "contactPatches: $name of patch 1" $got $want 0 1e-15
}
lassign [lrange $cp 3 6] lead a b p0
set N1 [lindex [eleResponse 1 contactForce] 0]
assertClose "contactPatches: p0 = 3N/(2 pi a b)" $p0 [expr {1.5 * $N1 / (acos(-1) * $a * $b)}] 1e-12
assertClose "contactPatches: no lead without yaw" $lead 0.0 0 1e-12
set np [expr {int([lindex [eleResponse 1 patches] 0])}]
foreach v [lrange $cp [expr {10 * $np}] end] { assertClose "contactPatches: zero beyond the patches" $v 0.0 0 0 }

# 3. One millimetre above nominal: the default datum keeps the user's gap (the shift is the
#    profiles' disagreement at the nominal pose, docs/wri-element.md "Vertical datum"), so the
#    wheel is not in contact — with -datum contact as with -datum nodes.
s1002Model 0.431 {} 0
assertClose "S1002 1 mm above: datum shift is the nominal one" [lindex [eleResponse 1 datum] 0] $gap 1e-9 1e-15
assertClose "S1002 1 mm above: placement kept" [lindex [eleResponse 1 datum] 1] 1e-3 1e-9
assertClose "S1002 1 mm above: no contact force" [lindex [eleResponse 1 contactForce] 0] 0.0 0 0
expectError "S1002 1 mm above, -datum contact" {analyze 1} "*element WRI 1: the wheel is not in contact with its rail (gap 1 mm)*"
s1002Model 0.431 {-datum nodes} 0
expectError "S1002 1 mm above, -datum nodes" {analyze 1} "*element WRI 1: the wheel is not in contact with its rail (gap 1.09 mm)*"
# 20 um below nominal: an overlap of 20 um on top of the nominal seat, the contact force at once.
s1002Model [expr {0.43 - 2e-5}] {} 0
assertClose "S1002 20 um low: datum shift is the nominal one" [lindex [eleResponse 1 datum] 0] $gap 1e-9 1e-15
assertClose "S1002 20 um low: placement kept" [lindex [eleResponse 1 datum] 1] -2e-5 1e-9
assertClose "S1002 20 um low: penetration 20 um (in the 1:40 rail frame: x cos 1.4 deg)" [lindex [eleResponse 1 penetration] 0] 2e-5 1e-3
assertTrue "S1002 20 um low: in contact from the start" {[lindex [eleResponse 1 contactForce] 0] > 0}
# A placement error beyond 5 mm is not taken silently.
expectError "S1002 6 mm above" {s1002Model 0.436 {} 0} "*element WRI 1: the wheel node is 6.00 mm above its nominal height*-datum nodes*"
expectError "-datum bad" {
  wipe; model BasicBuilder -ndm 3 -ndf 6; node 1 0 0.75 0; node 2 1 0.75 0; node 3 0.5 0.75 0.43
  element WRI 1 3 -rail 1 2 -v 0 -side left -datum rail
} "*-datum: expected contact*got 'rail'*"
done
