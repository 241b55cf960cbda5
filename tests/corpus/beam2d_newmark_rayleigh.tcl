# A 2D simply supported beam, lumped mass, Rayleigh damping from two frequencies, a short
# mid-span impulse from a Path series given by -dt and -values, Newmark, the Linear algorithm.
set out [lindex $argv 0]; file mkdir $out
wipe
model basic -ndm 2 -ndf 3
set n 16; set L 20.0
for {set i 0} {$i <= $n} {incr i} { node [expr {$i + 1}] [expr {$L * $i / $n}] 0.0 }
fix 1 1 1 0; fix [expr {$n + 1}] 0 1 0
geomTransf Linear 1
for {set i 1} {$i <= $n} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 0.5 3.0e10 0.04 1 -mass 1250.0 }
set lam [eigen 3]
set f [open $out/eigen.out w]; puts $f $lam; close $f
set w1 [expr {sqrt([lindex $lam 0])}]; set w2 [expr {sqrt([lindex $lam 1])}]
set z 0.03
rayleigh [expr {2 * $z * $w1 * $w2 / ($w1 + $w2)}] 0.0 0.0 [expr {2 * $z / ($w1 + $w2)}]
timeSeries Path 1 -dt 0.005 -values {0.0 0.5 1.0 0.5 0.0} -factor -1.0e5
pattern Plain 1 1 { load 9 0.0 1.0 0.0 }
recorder Node -file $out/mid.out -time -precision 12 -node 5 9 -dof 2 disp
recorder Node -file $out/mid_vel.out -time -precision 12 -node 9 -dof 2 vel
recorder Node -file $out/mid_acc.out -time -precision 12 -node 9 -dof 2 accel
constraints Plain; numberer RCM; system BandGeneral
test NormDispIncr 1e-12 10; algorithm Linear; integrator Newmark 0.5 0.25
analysis Transient
if {[analyze 300 0.002] != 0} { error "failed" }
