# `algorithm ModifiedNewton -reformRatio r` (wrisees only, docs/fe-core.md §5): the tangent is
# formed again within a step after an iteration whose norm fell by less than the factor r. On a
# hardening oscillator (a linear spring with a C |v|^2 damper, a large sine load, large steps)
# the modified iteration contracts by ~0.04 an iteration (7.7 a step against Newton's 4.4); with
# the ratio 0.03 it forms the tangent again where it contracts slower than that and takes fewer
# iterations than without (measured 1747 against 2314), more than Newton (1332), and lands on
# the same steps (each to the tolerance). Bad values and
# combinations are refused.
source testlib.tcl
source nonlinear_oscillator.tcl

proc run {algo} {
  nonlinearOscillator 10.0 4.0e4 300.0 2.0 0.2 5000.0
  test NormUnbalance 1e-7 100; algorithm {*}$algo
  integrator Newmark 0.5 0.25
  analysis Transient
  set u {}; set iters 0
  for {set i 0} {$i < 300} {incr i} {
    if {[analyze 1 0.004] != 0} { error "$algo: step [expr {$i + 1}] failed" }
    incr iters [testIter]
    lappend u [nodeDisp 2 1]
  }
  return [list $u $iters]
}

lassign [run Newton] un in
lassign [run ModifiedNewton] um im
lassign [run {ModifiedNewton -reformRatio 0.03}] ur ir
set scale 0.0
foreach x $un { set scale [expr {max($scale, abs($x))}] }
set worst 0.0
foreach a $ur b $un c $um { set worst [expr {max($worst, abs($a - $b), abs($a - $c))}] }
assertTrue "the load moves the mass ($scale m)" {$scale > 1e-3}
assertTrue "-reformRatio: the same steps as Newton and ModifiedNewton (worst [format %.2e $worst] m)" {$worst < 1e-8 * $scale}
assertTrue "-reformRatio: fewer iterations than ModifiedNewton ($ir against $im)" {$ir < $im}
assertTrue "-reformRatio: more iterations than Newton ($ir against $in)" {$ir > $in}
# A ratio no iteration exceeds, and each step's second iteration's: the modified iteration itself.
lassign [run {ModifiedNewton -reformRatio 0.999999}] u1 i1
assertTrue "-reformRatio near 1: ModifiedNewton's iterations ($i1 against $im)" {$i1 == $im}

wipe
model BasicBuilder -ndm 1 -ndf 1
foreach {args pattern} {
  {ModifiedNewton -reformRatio 1.5} "*-reformRatio: expected a ratio of successive norms in (0, 1), got 1.5*"
  {ModifiedNewton -reformRatio 0} "*-reformRatio: expected a ratio of successive norms in (0, 1), got 0*"
  {ModifiedNewton -reformRatio abc} "*-reformRatio*"
  {ModifiedNewton -reformRatio} "*-reformRatio*"
  {Newton -reformRatio 0.3} "*unknown option '-reformRatio'*"
  {ModifiedNewton -initial -reformRatio 0.3} "*-reformRatio re-forms the current tangent*"
  {ModifiedNewton -reformRatio 0.3 -factorOnce} "*-reformRatio re-forms the current tangent*"
} {
  expectError "algorithm $args" [list algorithm {*}$args] $pattern
}
done
