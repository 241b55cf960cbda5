# Every algorithm and numberer gives the same transient history on a linear model (to
# round-off), and the same converged state on a P-Delta (nonlinear) column.
source testlib.tcl
proc frame {transf} {
  wipe
  model BasicBuilder -ndm 2 -ndf 3
  node 1 0 0; node 2 0 3; node 3 4 3; node 4 4 0
  fix 1 1 1 1; fix 4 1 1 1
  geomTransf $transf 1
  geomTransf Linear 2
  element elasticBeamColumn 1 1 2 0.02 2e11 8e-5 1 -mass 150
  element elasticBeamColumn 2 2 3 0.02 2e11 8e-5 2 -mass 150
  element elasticBeamColumn 3 4 3 0.02 2e11 8e-5 1 -mass 150
  rayleigh 0.2 0 0.0005 0
}
proc run {algo numb} {
  frame Linear
  timeSeries Path 1 -dt 0.01 -values {0 1 0.5 -1 0 0.3 0}
  pattern Plain 1 1 { load 2 1.0e4 0 0 }
  constraints Plain; numberer $numb; system UmfPack
  test NormUnbalance 1e-6 20; eval algorithm $algo
  integrator Newmark 0.5 0.25; analysis Transient
  set h {}
  for {set i 0} {$i < 60} {incr i} { analyze 1 0.005; lappend h [nodeDisp 2 1] }
  return $h
}
set ref [run Linear RCM]
assertTrue "moves" {abs([lindex $ref 20]) > 1e-6}
foreach {algo numb} {Newton RCM Newton Plain ModifiedNewton RCM {Newton -initial} RCM KrylovNewton RCM NewtonLineSearch RCM {Linear -factorOnce} Plain} {
  set h [run $algo $numb]
  for {set i 0} {$i < 60} {incr i} {
    assertClose "$algo/$numb step $i" [lindex $h $i] [lindex $ref $i] 1e-9 1e-15
  }
}
# Nonlinear: P-Delta columns under gravity + lateral load, static.
proc pdelta {algo} {
  frame PDelta
  timeSeries Linear 1
  pattern Plain 1 1 { load 2 5.0e3 -8.0e5 0; load 3 0 -8.0e5 0 }
  constraints Plain; numberer RCM; system UmfPack
  test NormDispIncr 1e-12 50; eval algorithm $algo
  integrator LoadControl 0.25; analysis Static
  set rc [analyze 4]
  return [list $rc [nodeDisp 2 1]]
}
lassign [pdelta Newton] rc uN
assertTrue "Newton converges" {$rc == 0}
assertTrue "P-Delta amplifies" {$uN > 1.05 * 5.0e3 / (2 * 12 * 2e11 * 8e-5 / 27.0)}
foreach algo {ModifiedNewton KrylovNewton NewtonLineSearch {Newton -initialThenCurrent}} {
  lassign [pdelta $algo] rc u
  assertTrue "$algo converges" {$rc == 0}
  assertClose "$algo same state" $u $uN 1e-8
}
done
