# Newmark's averaged predictor (wrisees: U + dt V + dt^2 (A_n + A_{n-1}) / 4, docs/fe-core.md §4)
# on a nonlinear single-DOF oscillator (a linear spring and a viscous damper C |v|^0.5 under a
# sine load): the same converged steps as the extrapolated and the kept predictor (each to the
# tolerance), and fewer Newton iterations than either, as it starts closer to them. A change of
# dt (sub-steps) falls back to the extrapolated predictor until two steps of the new dt are
# committed; the run stays on the same steps through it.
source testlib.tcl
source nonlinear_oscillator.tcl

proc run {predictor dts} {
  nonlinearOscillator 100.0 4.0e4 300.0 0.5 0.25 1000.0
  test NormUnbalance 1e-8 50; algorithm Newton
  integrator Newmark 0.5 0.25 -predictor $predictor
  analysis Transient
  set u {}; set iters 0
  foreach {n dt} $dts {
    for {set i 0} {$i < $n} {incr i} {
      if {[analyze 1 $dt] != 0} { error "$predictor: a step failed" }
      incr iters [testIter]
      lappend u [nodeDisp 2 1]
    }
  }
  return [list $u $iters]
}

set dts {200 0.002 20 0.001 200 0.002}
lassign [run kept $dts] uk ik
lassign [run extrapolated $dts] ux ix
lassign [run averaged $dts] ua ia
set scale 0.0
foreach x $uk { set scale [expr {max($scale, abs($x))}] }
assertTrue "the load moves the mass ($scale m)" {$scale > 1e-3}
set worst 0.0
foreach a $ua x $ux k $uk {
  set worst [expr {max($worst, abs($a - $x), abs($a - $k))}]
}
assertTrue "averaged: the same steps as extrapolated and kept (worst [format %.2e $worst] m)" {$worst < 1e-9 * $scale + 1e-12}
assertTrue "averaged: fewer Newton iterations ($ia) than extrapolated ($ix)" {$ia < $ix}
assertTrue "extrapolated: fewer than kept ($ix vs $ik)" {$ix < $ik}

# A change of the model between analyze calls (here one spring replaced by another, the same
# two equations) may renumber the equations; A_{n-1} was kept in the old numbering, so the
# step after it starts from the extrapolated predictor: its iterations are exactly those of a
# run switched to `-predictor extrapolated` for that step (and, without the change, the
# averaged start is not that one).
proc twoMasses {change switch} {
  nonlinearOscillator 100.0 4.0e4 300.0 0.5 0.25 1000.0
  node 3 0.0 -mass 50.0
  element zeroLength 2 2 3 -mat 1 -dir 1
  test NormUnbalance 1e-8 50; algorithm Newton
  integrator Newmark 0.5 0.25 -predictor averaged
  analysis Transient
  for {set i 0} {$i < 150} {incr i} {
    if {[analyze 1 0.002] != 0} { error "two masses: a step failed" }
  }
  if {$change} {
    remove element 2
    element zeroLength 3 1 3 -mat 1 -dir 1
  }
  if {$switch} { integrator Newmark 0.5 0.25 -predictor extrapolated }
  if {[analyze 1 0.002] != 0} { error "two masses: the step after the change failed" }
  return [testNorms]
}
set changedAveraged [twoMasses 1 0]
set changedExtrapolated [twoMasses 1 1]
assertTrue "after a model change: the extrapolated start ($changedAveraged vs $changedExtrapolated)" \
    {$changedAveraged eq $changedExtrapolated}
set keptAveraged [twoMasses 0 0]
set keptExtrapolated [twoMasses 0 1]
assertTrue "without the change the averaged start differs ($keptAveraged vs $keptExtrapolated)" \
    {$keptAveraged ne $keptExtrapolated}
done
