# rigidLink beam/bar and equalDOF kinematics under Transformation and Penalty;
# Plain refuses what it cannot enforce; moving a load through a rigid link.
source testlib.tcl
proc build {handler} {
  wipe
  model BasicBuilder -ndm 3 -ndf 6
  node 1 0 0 0
  node 2 5 0 0
  node 3 5 0.5 1.2      ;# rigidly attached to 2
  node 5 5 2 0          ;# second cantilever tip, equalDOF uz to node 2
  node 6 0 2 0
  fix 1 1 1 1 1 1 1
  fix 6 1 1 1 1 1 1
  geomTransf Linear 1 0 0 1
  element elasticBeamColumn 1 1 2 0.01 2e11 8e10 3e-5 2e-5 1e-5 1
  element elasticBeamColumn 2 6 5 0.01 2e11 8e10 3e-5 2e-5 1e-5 1
  rigidLink beam 2 3
  equalDOF 2 5 3
  timeSeries Linear 1
  pattern Plain 1 1 { load 3 100 200 -300 10 20 30 }
  eval constraints $handler
  numberer RCM; system UmfPack; test NormUnbalance $::tol 5; algorithm Newton
  integrator LoadControl 1.0; analysis Static
  return [analyze 1]
}
set ::tol 1e-6
assertTrue "Transformation analyze" {[build Transformation] == 0}
set ur [nodeDisp 2]; set uc [nodeDisp 3]
set d {0 0.5 1.2}
lassign [lrange $ur 3 5] rx ry rz
lassign $d dx dy dz
assertClose "ux_c" [lindex $uc 0] [expr {[lindex $ur 0] + $dz*$ry - $dy*$rz}] 1e-12 1e-15
assertClose "uy_c" [lindex $uc 1] [expr {[lindex $ur 1] - $dz*$rx + $dx*$rz}] 1e-12 1e-15
assertClose "uz_c" [lindex $uc 2] [expr {[lindex $ur 2] + $dy*$rx - $dx*$ry}] 1e-12 1e-15
for {set i 3} {$i < 6} {incr i} { assertClose "rot $i" [lindex $uc $i] [lindex $ur $i] 1e-12 1e-15 }
assertClose "equalDOF uz" [nodeDisp 5 3] [nodeDisp 2 3] 1e-12 1e-15
# Equilibrium: the two supports carry the applied load.
reactions
set sum 0.0
foreach n {1 6} { set sum [expr {$sum + [nodeReaction $n 3]}] }
assertClose "sum Rz" $sum 300.0 1e-9
set transform [nodeDisp 2 3]
# Penalty with large factors agrees to ~1e-6 relative.
set ::tol 1e-3  ;# penalty round-off floor: alpha * eps * |u|
assertTrue "Penalty analyze" {[build {Penalty 1e13 1e13}] == 0}
assertClose "Penalty vs Transformation" [nodeDisp 2 3] $transform 1e-4
# Plain cannot enforce rigidLink beam: a clear error instead of OpenSees' warning + singular model.
expectError "Plain + rigidLink" {build Plain} "*constraints Plain cannot enforce rigidLink beam*"
# Non-homogeneous sp under Transformation: prescribed displacement.
wipe
model BasicBuilder -ndm 2 -ndf 3
node 1 0 0; node 2 4 0
fix 1 1 1 1
fix 2 0 0 1
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.01 2e11 1e-5 1
timeSeries Linear 1
pattern Plain 1 1 { sp 2 2 0.01 }
constraints Transformation; numberer Plain; system BandGeneral; test NormUnbalance 1e-6 5
algorithm Newton; integrator LoadControl 0.5; analysis Static
analyze 2
assertClose "sp value" [nodeDisp 2 2] 0.01 1e-12
reactions
assertClose "sp reaction = 12EI/L^3 * d (both ends clamped)" [nodeReaction 2 2] [expr {12*2e11*1e-5/64.0*0.01}] 1e-9
expectError "Plain + nonzero sp" {
  wipeAnalysis; constraints Plain; analysis Static; analyze 1
} "*sp on node 2 dof 2 has a non-zero value*"
done
