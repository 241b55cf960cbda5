# constraints Lagrange as OpenSees users give it: a 2D two-bay frame with equalDOF floor
# links, a rigidLink beam to an eccentric mass node and a prescribed support settlement (sp),
# gravity then a lateral Path load in a transient; UmfPack (Lagrange needs a general solver),
# NormUnbalance (in OpenSees the multipliers are unknowns, so NormDispIncr measures forces).
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 2 -ndf 3
foreach i {1 2 3} x {0.0 6.0 12.0} {
  node $i $x 0.0; fix $i 1 1 1
  node [expr {10 + $i}] $x 4.0 -mass 1.0e4 1.0e4 0.0
}
node 20 6.0 5.0 -mass 2.0e4 2.0e4 5.0e4
rigidLink beam 12 20
equalDOF 12 11 1; equalDOF 12 13 1
geomTransf PDelta 1; geomTransf Linear 2
foreach i {1 2 3} { element elasticBeamColumn $i $i [expr {10 + $i}] 0.09 3.0e10 6.75e-4 1 }
element elasticBeamColumn 4 11 12 0.12 3.0e10 1.6e-3 2
element elasticBeamColumn 5 12 13 0.12 3.0e10 1.6e-3 2
pattern Plain 1 Linear { foreach n {11 12 13} { load $n 0.0 -2.0e5 0.0 }; load 20 0.0 -1.0e5 0.0 }
constraints Lagrange
numberer RCM; system UmfPack
test NormUnbalance 1e-6 20; algorithm Newton; integrator LoadControl 0.25
analysis Static
if {[analyze 4] != 0} { error "gravity failed" }
set f [open $out/static.out w]
foreach n {11 12 13 20} { puts $f [nodeDisp $n] }
close $f
loadConst -time 0.0
wipeAnalysis
timeSeries Path 2 -time {0.0 0.2 0.4 0.6 4.0} -values {0.0 1.0 -0.5 0.0 0.0} -factor 8.0e4
pattern Plain 2 2 { load 20 1.0 0.0 0.0 }
recorder Node -file $out/floor.out -time -precision 12 -node 11 13 20 -dof 1 2 3 disp
recorder Element -file $out/columns.out -time -precision 12 -ele 1 2 3 localForce
constraints Lagrange 1.0 1.0
numberer RCM; system UmfPack
test NormUnbalance 1e-6 20; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 200 0.01] != 0} { error "transient failed" }
