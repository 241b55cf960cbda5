# A tall P-Delta pier with a heavy head mass swaying under a pulse: KrylovNewton, then the
# same with Newton -initialThenCurrent, each its own analysis from the start.
set out [lindex $argv 0]; file mkdir $out
foreach name {krylov initial_then_current} alg {{KrylovNewton -maxDim 4} {Newton -initialThenCurrent}} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  for {set i 0} {$i <= 10} {incr i} { node [expr {$i + 1}] 0.0 0.0 [expr {3.0 * $i}] }
  mass 11 2.0e5 2.0e5 2.0e5 0.0 0.0 0.0
  fix 1 1 1 1 1 1 1
  geomTransf PDelta 1 1 0 0
  for {set i 1} {$i <= 10} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 3.0 3.0e10 1.25e10 2.0 1.0 1.0 1 -mass 7500.0 }
  pattern Plain 1 Constant { load 11 0 0 [expr {-2.0e5 * 9.81}] 0 0 0 }
  timeSeries Path 2 -time {0.0 0.3 0.6 5.0} -values {0.0 1.0 0.0 0.0}
  pattern Plain 2 2 { load 11 3.0e5 1.0e5 0 0 0 0 }
  recorder Node -file $out/$name.out -time -precision 12 -node 6 11 -dof 1 2 3 disp
  constraints Plain; numberer RCM; system UmfPack
  test NormDispIncr 1e-11 50; algorithm {*}$alg; integrator Newmark 0.5 0.25
  analysis Transient
  if {[analyze 150 0.01] != 0} { error "$alg failed" }
}
