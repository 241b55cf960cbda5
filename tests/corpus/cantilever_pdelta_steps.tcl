# A slender column under an axial load of 60 % of Euler's and a lateral force, P-Delta
# transformation, LoadControl in 8 steps, NormDispIncr; a Node recorder of every step.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
set H 6.0; set n 12
for {set i 0} {$i <= $n} {incr i} { node [expr {$i + 1}] 0.0 0.0 [expr {$H * $i / $n}] }
fix 1 1 1 1 1 1 1
geomTransf PDelta 1 1 0 0
set E 2.0e11; set I 1.0e-5
for {set i 1} {$i <= $n} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 4.0e-3 $E 7.7e10 2.0e-5 $I $I 1 }
set Pcr [expr {acos(-1)**2 * $E * $I / (4.0 * $H * $H)}]
pattern Plain 1 Linear { load [expr {$n + 1}] 2000.0 500.0 [expr {-0.6 * $Pcr}] 0 0 0 }
recorder Node -file $out/top.out -time -precision 12 -node [expr {$n + 1}] -dof 1 2 3 disp
recorder Element -file $out/base.out -time -precision 12 -ele 1 force
constraints Plain; numberer RCM; system BandSPD
test NormDispIncr 1e-12 20; algorithm Newton; integrator LoadControl 0.125
analysis Static
if {[analyze 8] != 0} { error "failed" }
