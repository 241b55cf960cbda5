# A beam on six supports that are stiff in compression and soft in tension (uniaxialMaterial
# Elastic with Eneg), 3D twoNodeLinks with -orient, an uplifting end load in steps.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
geomTransf Linear 1 0 0 1
for {set i 0} {$i <= 10} {incr i} { node [expr {$i + 1}] [expr {1.5 * $i}] 0.0 0.5 }
uniaxialMaterial Elastic 1 1.0e6 0.0 5.0e8
uniaxialMaterial Elastic 2 1.0e7
for {set i 0} {$i <= 10} {incr i 2} {
  node [expr {100 + $i}] [expr {1.5 * $i}] 0.0 0.0; fix [expr {100 + $i}] 1 1 1 1 1 1
  element twoNodeLink [expr {100 + $i}] [expr {100 + $i}] [expr {$i + 1}] -mat 1 2 2 -dir 1 2 3 -orient 0 0 1 1 0 0
}
fix 1 0 0 0 1 0 1
for {set i 1} {$i <= 10} {incr i} { element elasticBeamColumn $i $i [expr {$i + 1}] 0.05 2.0e11 8.0e10 1.0e-5 4.0e-4 1.0e-4 1 }
pattern Plain 1 Linear { for {set i 1} {$i <= 11} {incr i} { load $i 0 0 -2.0e4 0 0 0 }; load 11 0 0 3.0e5 0 0 0 }
recorder Node -file $out/deflection.out -time -precision 12 -node 1 6 11 -dof 3 disp
recorder Element -file $out/supports.out -time -precision 12 -ele 100 106 110 basicForce
constraints Plain; numberer RCM; system UmfPack
test NormDispIncr 1e-12 20; algorithm Newton; integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { error "failed" }
