# Staged analysis with prescribed motions: a static settlement of the middle support by sp in a
# pattern (its only constraint) (Transformation), loadConst, then a transient support motion (sp in a Path-series
# pattern) with Rayleigh damping set after an eigen analysis between the stages.
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 12} {incr i} { node [expr {$i + 1}] [expr {2.0 * $i}] 0.0 -mass 800.0 800.0 0.0 }
fix 1 1 1 0; fix 13 0 1 0
geomTransf Linear 1
for {set i 1} {$i <= 12} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 0.08 3.0e10 2.5e-3 1 }
pattern Plain 1 Linear { sp 7 2 -0.01 }
constraints Transformation; numberer RCM; system BandGeneral
test NormDispIncr 1e-12 10; algorithm Newton; integrator LoadControl 0.5
analysis Static
if {[analyze 2] != 0} { error "settlement failed" }
set f [open $out/settlement.out w]
foreach n {4 7 10} { puts $f "[nodeDisp $n 2] [nodeReaction $n 2]" }
reactions
foreach n {1 7 13} { puts $f [nodeReaction $n] }
close $f
loadConst -time 0.0
set lam [eigen 2]
set f [open $out/eigen.out w]; puts $f $lam; close $f
set w1 [expr {sqrt([lindex $lam 0])}]; set w2 [expr {sqrt([lindex $lam 1])}]
rayleigh [expr {0.04 * $w1 * $w2 / ($w1 + $w2)}] 0.0 0.0 [expr {0.04 / ($w1 + $w2)}]
wipeAnalysis
timeSeries Path 2 -dt 0.02 -values {0.0 0.004 0.01 0.004 -0.006 -0.002 0.0}
pattern Plain 2 2 { sp 13 1 1.0 }
recorder Node -file $out/motion.out -time -precision 12 -node 4 10 13 -dof 1 2 disp
constraints Transformation; numberer RCM; system UmfPack
test NormDispIncr 1e-12 10; algorithm Newton; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 200 0.005] != 0} { error "motion failed" }
