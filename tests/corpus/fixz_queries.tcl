# fixZ and fixX on a 3D space truss of elastic beams, then the query commands users write
# out: getNodeTags, getEleTags, nodeCoord, nodeDisp per dof, eleResponse of a few elements.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
set k 0
foreach z {0.0 3.0 6.0} { foreach x {0.0 4.0} { foreach y {0.0 4.0} { node [incr k] $x $y $z } } }
fixZ 0.0 1 1 1 1 1 1
fixX 4.0 0 0 0 1 0 0
geomTransf Linear 1 1 0 0
geomTransf Linear 2 0 0 1
set e 0
for {set i 1} {$i <= 8} {incr i} { element elasticBeamColumn [incr e] $i [expr {$i + 4}] 0.02 2.0e11 8.0e10 1.0e-5 8.0e-6 8.0e-6 1 }
foreach lvl {4 8} { foreach {a b} {1 2 2 4 4 3 3 1 1 4} {
  element elasticBeamColumn [incr e] [expr {$lvl + $a}] [expr {$lvl + $b}] 0.015 2.0e11 8.0e10 6.0e-6 5.0e-6 5.0e-6 2
} }
pattern Plain 1 Linear { load 12 5.0e3 2.0e3 -1.0e4 0 0 0; load 9 0 -3.0e3 -1.0e4 0 0 0 }
constraints Plain; numberer RCM; system ProfileSPD
test NormUnbalance 1e-8 10; algorithm Newton; integrator LoadControl 1.0
analysis Static
analyze 1
set f [open $out/queries.out w]
puts $f [getNodeTags]; puts $f [getEleTags]
foreach n {5 9 12} { puts $f "[nodeCoord $n] [nodeDisp $n 1] [nodeDisp $n 3] [nodeDisp $n 5]" }
foreach el {1 9 18} { puts $f [eleResponse $el basicForce] }
close $f
