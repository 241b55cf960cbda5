# The same kind of beam with a consistent mass matrix (-cMass): eigenvalues, then free
# vibration from an initial static deflection released in a transient.
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 2 -ndf 3
set n 10; set L 12.0
for {set i 0} {$i <= $n} {incr i} { node [expr {$i + 1}] [expr {$L * $i / $n}] 0.0 }
fix 1 1 1 1
geomTransf Linear 1
for {set i 1} {$i <= $n} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 0.02 2.0e11 1.5e-4 1 -mass 157.0 -cMass }
set f [open $out/eigen.out w]; puts $f [eigen 4]; close $f
pattern Plain 1 Linear { load [expr {$n + 1}] 0.0 -1.0e4 0.0 }
constraints Plain; numberer Plain; system ProfileSPD
test NormUnbalance 1e-6 10; algorithm Newton; integrator LoadControl 1.0
analysis Static
analyze 1
loadConst -time 0.0
remove loadPattern 1
wipeAnalysis
recorder Node -file $out/tip.out -time -precision 12 -node 6 11 -dof 2 3 disp
constraints Plain; numberer Plain; system ProfileSPD
test NormDispIncr 1e-12 10; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 200 0.001] != 0} { error "failed" }
