# A 2D two-bay portal frame: P-Delta columns, beams, equalDOF rigid floor, gravity then a
# lateral push in a second stage (loadConst), Transformation and BandGeneral.
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 2 -ndf 3
foreach i {1 2 3} x {0.0 6.0 12.0} {
  node $i $x 0.0; node [expr {10 + $i}] $x 4.0
  fix $i 1 1 1
}
equalDOF 11 12 1; equalDOF 11 13 1
geomTransf PDelta 1; geomTransf Linear 2
foreach i {1 2 3} { element elasticBeamColumn $i $i [expr {10 + $i}] 0.09 3.0e10 6.75e-4 1 }
element elasticBeamColumn 4 11 12 0.12 3.0e10 1.6e-3 2
element elasticBeamColumn 5 12 13 0.12 3.0e10 1.6e-3 2
pattern Plain 1 Linear { foreach n {11 12 13} { load $n 0.0 -4.0e5 0.0 } }
constraints Transformation; numberer RCM; system BandGeneral
test NormDispIncr 1e-12 20; algorithm Newton; integrator LoadControl 0.25
analysis Static
if {[analyze 4] != 0} { error "gravity failed" }
loadConst -time 0.0
pattern Plain 2 Linear { load 11 5.0e4 0.0 0.0 }
recorder Node -file $out/roof.out -time -precision 12 -node 11 12 13 -dof 1 2 3 disp
recorder Element -file $out/columns.out -time -precision 12 -ele 1 2 3 localForce
integrator LoadControl 0.1
if {[analyze 10] != 0} { error "push failed" }
