# A 3D cantilever of ten elastic beams under tip forces and moments: Plain constraints, the
# default system (ProfileSPD), one load step; displacements, element forces and reactions.
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 3 -ndf 6
for {set i 0} {$i <= 10} {incr i} { node [expr {$i + 1}] [expr {0.4 * $i}] 0.0 0.0 }
fix 1 1 1 1 1 1 1
geomTransf Linear 1 0 0 1
for {set i 1} {$i <= 10} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 0.01 2.1e11 8.1e10 2.0e-5 8.0e-6 3.0e-5 1 }
pattern Plain 1 Linear { load 11 100.0 -2000.0 3000.0 50.0 -80.0 120.0 }
constraints Plain; numberer Plain
test NormUnbalance 1e-8 10; algorithm Newton; integrator LoadControl 1.0
analysis Static
analyze 1
set f [open $out/result.out w]
foreach n {6 11} { puts $f [nodeDisp $n] }
foreach e {1 10} { puts $f [eleResponse $e force]; puts $f [eleResponse $e localForce] }
reactions
puts $f [nodeReaction 1]
close $f
