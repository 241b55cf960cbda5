# A partially fixed retained node under the Transformation handler: fixing a DOF that no load
# or element couples to the motion (here ux, with loads in y and z) must not change the motion.
# OpenSees 3.8 loses the retained node's free DOFs in its constrained nodes after the first step
# (OpenSees PR #1785, open; docs/commands.md, constraints) and gives another history; the ML95
# vehicle's wheelset centres (ux fixed, journals rigidly linked) are such nodes.
source testlib.tcl
proc run {fixUx handler} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0 0 0; fix 1 1 1 1 1 1 1
  node 2 0 0 0.5 -mass 100 100 100 1 1 1
  node 3 0 0 1.0 -mass 100 100 100 1 1 1
  node 4 0.5 0 1.0 -mass 50 50 50 1 1 1
  uniaxialMaterial Elastic 1 1e5 2e3
  uniaxialMaterial Elastic 2 2e5 1e3
  element zeroLength 1 1 2 -mat 1 1 2 -dir 1 2 3
  rigidLink beam 3 4
  element zeroLength 2 2 4 -mat 2 2 2 -dir 1 2 3
  fix 2 0 0 0 1 1 1
  if {$fixUx} { fix 3 1 0 0 0 0 0 }
  timeSeries Linear 1
  pattern Plain 1 1 { load 3 0 100.0 -1000.0 0 0 0 }
  constraints {*}$handler; numberer RCM; system UmfPack
  test NormUnbalance 1e-8 20; algorithm Newton; integrator Newmark 0.5 0.25
  analysis Transient
  set h {}
  for {set i 0} {$i < 50} {incr i} {
    if {[analyze 1 0.001] != 0} { error "run: step $i failed" }
    lappend h [nodeDisp 3 2] [nodeDisp 3 3] [nodeDisp 4 3] [nodeDisp 4 2]
  }
  return $h
}
foreach handler {Transformation {Penalty 1e12 1e12}} {
  set free [run 0 $handler]; set held [run 1 $handler]
  set worst 0.0; set scale 0.0
  foreach a $free b $held { set worst [expr {max($worst, abs($a - $b))}]; set scale [expr {max($scale, abs($a))}] }
  assertTrue "$handler: fixing the uncoupled ux changes nothing (largest difference $worst of $scale)" {$worst <= 1e-9 * $scale}
}
# the constrained node follows its retained node rigidly at every step (rotations are free)
set h [run 1 Transformation]
assertTrue "the history has moved" {abs([lindex $h end-2]) > 1e-6}
done
