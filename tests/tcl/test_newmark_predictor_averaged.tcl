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
done
