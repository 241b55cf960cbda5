# Tall elastomeric bearings as twoNodeLinks with -pDelta moment ratios and -shearDist under
# a heavy deck (3D), gravity then a lateral load in steps; forces in all frames recorded.
set out [lindex $argv 0]; file mkdir $out
wipe
model BasicBuilder -ndm 3 -ndf 6
uniaxialMaterial Elastic 1 3.0e9
uniaxialMaterial Elastic 2 1.2e6
uniaxialMaterial Elastic 3 5.0e7
set k 0
foreach x {0.0 10.0} { foreach y {-2.0 2.0} {
  incr k
  node $k $x $y 0.0; fix $k 1 1 1 1 1 1
  node [expr {10 + $k}] $x $y 0.35
  element twoNodeLink $k $k [expr {10 + $k}] -mat 1 2 2 3 3 3 -dir 1 2 3 4 5 6 -orient 0 0 1 1 0 0 -pDelta 0.5 0.5 0.5 0.5 -shearDist 0.5 0.5
} }
node 20 5.0 0.0 0.9 -mass 1.0e5 1.0e5 1.0e5 1.0e6 1.0e6 1.0e6
foreach n {11 12 13 14} { rigidLink beam 20 $n }
pattern Plain 1 Linear { load 20 0 0 -9.81e5 0 0 0 }
constraints Transformation; numberer RCM; system UmfPack
test NormDispIncr 1e-12 20; algorithm Newton; integrator LoadControl 0.5
analysis Static
if {[analyze 2] != 0} { error "gravity failed" }
loadConst -time 0.0
pattern Plain 2 Linear { load 20 4.0e4 2.0e4 0 0 0 1.0e4 }
recorder Node -file $out/deck.out -time -precision 12 -node 20 -dof 1 2 3 4 5 6 disp
recorder Element -file $out/bearing.out -time -precision 12 -ele 1 4 localForce
recorder Element -file $out/bearing_basic.out -time -precision 12 -ele 2 basicForce
integrator LoadControl 0.2
if {[analyze 5] != 0} { error "push failed" }
